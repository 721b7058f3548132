using System;

namespace UnityEngine
{
    public partial class Transform : Component
    {
        public Transform parent { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public Vector3 position { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public Vector3 localPosition { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public Quaternion localRotation { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public Vector3 localScale { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public Vector3 lossyScale => throw new NotSupportedException();

        public void SetParent(Transform parent, bool worldPositionStays) => throw new NotSupportedException();
        public void SetPositionAndRotation(Vector3 position, Quaternion rotation) => throw new NotSupportedException();
    }
}
