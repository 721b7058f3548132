using System;

namespace UnityEngine
{
    public partial class Debug
    {
        public static void LogError(object message) => throw new NotSupportedException();
        public static void LogError(object message, Object context) => throw new NotSupportedException();
        public static void LogWarning(object message, Object context) => throw new NotSupportedException();
    }
}
