namespace UnityEngine
{
    public static partial class Time
    {
        public static int frameCount => throw null;
    }
}
