namespace UnityEngine
{
    [System.AttributeUsage(System.AttributeTargets.Field)]
    public sealed partial class SerializeField : System.Attribute
    {
    }
}
