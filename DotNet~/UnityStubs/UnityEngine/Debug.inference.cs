namespace UnityEngine
{
    public partial class Debug
    {
        public static void LogError(object message, Object context) { }
        public static void LogWarning(object message, Object context) { }
        public static void LogException(System.Exception exception, Object context) { }
    }
}
