using System;

namespace UnityEngine
{
    public partial class Object
    {
        public static T Instantiate<T>(T original, Transform parent) where T : Object => throw new NotSupportedException();
    }
}
