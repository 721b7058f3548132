using System;

namespace UnityEditor
{
    public partial class SerializedObject
    {
        public SerializedObject(UnityEngine.Object obj) => throw new NotSupportedException();

        public SerializedProperty FindProperty(string propertyPath) => throw new NotSupportedException();
    }
}
