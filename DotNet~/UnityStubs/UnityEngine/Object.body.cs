using System;

namespace UnityEngine
{
    public partial class Object
    {
        public string name { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public static T Instantiate<T>(T original, Transform parent) where T : Object => throw new NotSupportedException();
    }
}
