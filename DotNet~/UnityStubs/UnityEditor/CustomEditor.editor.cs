using System;

namespace UnityEditor
{
    [AttributeUsage(AttributeTargets.Class, AllowMultiple = true)]
    public partial class CustomEditor : Attribute
    {
        public CustomEditor(Type inspectedType) { }
    }
}
