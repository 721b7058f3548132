namespace UnityEngine
{
    public partial class Component
    {
        public Transform transform => throw null;
        public GameObject gameObject => throw null;
    }
}
