namespace UnityEngine
{
    public partial class Object
    {
        public string name { get => throw null; set { } }
        public static void Destroy(Object obj) { }
    }
}
