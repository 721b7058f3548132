namespace UnityEngine
{
    public partial class Application
    {
        public static string persistentDataPath => throw null;
        public static bool isPlaying => throw null;
        public static string unityVersion => throw null;
    }
}
