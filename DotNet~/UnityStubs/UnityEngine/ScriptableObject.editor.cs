namespace UnityEngine
{
    public partial class ScriptableObject
    {
        public static T CreateInstance<T>() where T : ScriptableObject => throw null;
    }
}
