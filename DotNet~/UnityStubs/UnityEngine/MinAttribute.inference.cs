namespace UnityEngine
{
    [System.AttributeUsage(System.AttributeTargets.Field)]
    public sealed partial class MinAttribute : System.Attribute
    {
        public MinAttribute(float min) { }
    }
}
