using System;

namespace UnityEngine
{
    public partial class Debug
    {
        public static void LogError(object message) => throw new NotSupportedException();
    }
}
