namespace UnityEditor
{
    public sealed partial class EditorApplication
    {
        public delegate void CallbackFunction();

        public static CallbackFunction update;
        public static double timeSinceStartup => throw null;
        public static bool isPlaying { get => throw null; set { } }
    }
}
