using System;

namespace UnityEngine
{
    public partial class Camera : Behaviour
    {
        public static Camera main => throw new NotSupportedException();
        public float nearClipPlane { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
