namespace UnityEditor
{
    public enum SerializedPropertyType
    {
        ObjectReference = 5,
    }
}
