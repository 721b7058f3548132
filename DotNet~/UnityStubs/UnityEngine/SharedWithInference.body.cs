// Members that the unity-inference branch stubs too (in its <Type>.inference.cs files), gathered here so that a
// merge keeps exactly one declaration of each: delete this file when those files arrive.
using System;

namespace UnityEngine
{
    public partial class Component
    {
        public Transform transform => throw new NotSupportedException();
        public GameObject gameObject => throw new NotSupportedException();
    }

    public partial class Object
    {
        public string name { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }

    public sealed partial class GameObject
    {
        public void SetActive(bool value) => throw new NotSupportedException();
    }

    public partial class Debug
    {
        public static void LogError(object message, Object context) => throw new NotSupportedException();
        public static void LogWarning(object message, Object context) => throw new NotSupportedException();
    }
}
