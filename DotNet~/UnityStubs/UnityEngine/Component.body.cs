using System;

namespace UnityEngine
{
    public partial class Component : Object
    {
        public Transform transform => throw new NotSupportedException();
        public GameObject gameObject => throw new NotSupportedException();
    }
}
