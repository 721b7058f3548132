namespace UnityEngine
{
    [System.AttributeUsage(System.AttributeTargets.Field)]
    public sealed partial class RangeAttribute : System.Attribute
    {
        public RangeAttribute(float min, float max) { }
    }
}
