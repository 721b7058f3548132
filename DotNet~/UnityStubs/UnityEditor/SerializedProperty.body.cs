using System;

namespace UnityEditor
{
    public partial class SerializedProperty
    {
        public SerializedPropertyType propertyType => throw new NotSupportedException();
        public UnityEngine.Object objectReferenceValue { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
