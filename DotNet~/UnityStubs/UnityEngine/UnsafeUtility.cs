// Stand-in for the one Collections API the conversions use.
using System;

namespace Unity.Collections.LowLevel.Unsafe
{
    public static partial class UnsafeUtility
    {
        public static ref T As<U, T>(ref U from) => throw new NotSupportedException();
    }
}
