namespace UnityEngine
{
    public static partial class JsonUtility
    {
        public static T FromJson<T>(string json) => throw null;
    }
}
