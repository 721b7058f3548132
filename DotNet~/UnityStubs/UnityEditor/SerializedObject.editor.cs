namespace UnityEditor
{
    public partial class SerializedObject
    {
        public void Update() { }
        public bool ApplyModifiedProperties() => throw null;
    }
}
