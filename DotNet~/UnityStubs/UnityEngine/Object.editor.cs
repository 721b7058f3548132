namespace UnityEngine
{
    public partial class Object
    {
        public static T FindFirstObjectByType<T>() where T : Object => throw null;
    }
}
