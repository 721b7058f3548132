namespace Unity.Collections
{
    [System.AttributeUsage(System.AttributeTargets.Field | System.AttributeTargets.Parameter)]
    public sealed partial class ReadOnlyAttribute : System.Attribute
    {
    }
}
