namespace UnityEditor
{
    public partial class Editor : UnityEngine.ScriptableObject
    {
        public UnityEngine.Object target { get => throw null; set { } }
        public SerializedObject serializedObject => throw null;
        public virtual void OnInspectorGUI() { }
    }
}
