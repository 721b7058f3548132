namespace UnityEngine
{
    public partial class Component
    {
        public T GetComponent<T>() => throw null;
        public T[] GetComponentsInChildren<T>() => throw null;
    }
}
