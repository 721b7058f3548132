using System;

namespace UnityEditor
{
    public sealed partial class Selection
    {
        public static UnityEngine.GameObject activeGameObject { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
