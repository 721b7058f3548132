using System;

namespace UnityEngine
{
    public static partial class Time
    {
        public static double realtimeSinceStartupAsDouble => throw new NotSupportedException();
    }
}
