namespace UnityEditor
{
    public partial class SerializedProperty
    {
        public SerializedProperty FindPropertyRelative(string relativePropertyName) => throw null;
    }
}
