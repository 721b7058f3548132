namespace UnityEngine
{
    public partial class Debug
    {
        public static void Log(object message, Object context) { }
        public static void LogWarning(object message) { }
    }
}
