using System;

namespace UnityEngine
{
    public sealed partial class GameObject : Object
    {
        public Transform transform => throw new NotSupportedException();

        public static GameObject CreatePrimitive(PrimitiveType type) => throw new NotSupportedException();

        public string tag { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public T GetComponent<T>() => throw new NotSupportedException();
        public T[] GetComponentsInChildren<T>(bool includeInactive) => throw new NotSupportedException();
    }
}
