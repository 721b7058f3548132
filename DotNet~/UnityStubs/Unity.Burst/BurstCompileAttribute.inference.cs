// Compile-only stand-in for com.unity.burst's attribute (signatures as in the package). Nothing runs it.
namespace Unity.Burst
{
    [System.AttributeUsage(System.AttributeTargets.Class | System.AttributeTargets.Struct | System.AttributeTargets.Method | System.AttributeTargets.Assembly)]
    public partial class BurstCompileAttribute : System.Attribute
    {
        public BurstCompileAttribute(FloatPrecision floatPrecision, FloatMode floatMode) { }
    }
}
