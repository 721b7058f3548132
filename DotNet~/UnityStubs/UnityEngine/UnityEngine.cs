// Stand-ins for UnityEngine's core types, declared with the kinds Unity 6 uses (fields vs properties, structs vs
// classes) so that code compiling here compiles in Unity; see the project file.
using System;

namespace UnityEngine
{
    public partial struct Vector3
    {
        public float x;
        public float y;
        public float z;

        public Vector3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    }

    public partial struct Quaternion
    {
        public float x;
        public float y;
        public float z;
        public float w;

        public Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }

        public static Quaternion identity => new Quaternion(0f, 0f, 0f, 1f);
    }

    public partial class Object
    {
        protected Object() { }

        public static void DestroyImmediate(Object obj) => throw new NotSupportedException();
    }

    public sealed partial class GameObject : Object
    {
        public GameObject(string name) => throw new NotSupportedException();

        public T AddComponent<T>() where T : Component => throw new NotSupportedException();
    }

    public partial class Component : Object
    {
        protected Component() { }
    }

    public partial class Behaviour : Component
    {
        protected Behaviour() { }
    }

    public partial class MonoBehaviour : Behaviour
    {
        protected MonoBehaviour() { }
    }

    public partial class Transform : Component
    {
        protected Transform() { }

        public Quaternion rotation { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }

        public Vector3 TransformPoint(Vector3 position) => throw new NotSupportedException();
    }

    public static partial class Time
    {
        public static double unscaledTimeAsDouble => throw new NotSupportedException();
    }

    [AttributeUsage(AttributeTargets.Class)]
    public sealed partial class AddComponentMenu : Attribute
    {
        public AddComponentMenu(string menuName) { }
    }

    [AttributeUsage(AttributeTargets.Class)]
    public sealed partial class DisallowMultipleComponent : Attribute
    {
    }

    [AttributeUsage(AttributeTargets.Field)]
    public sealed partial class TooltipAttribute : Attribute
    {
        public TooltipAttribute(string tooltip) { }
    }
}
