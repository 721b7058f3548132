// UnityEngine.XR.CommonUsages members the fallback device source reads.
namespace UnityEngine.XR
{
    public static partial class CommonUsages
    {
        public static InputFeatureUsage<InputTrackingState> trackingState;
        public static InputFeatureUsage<bool> userPresence;
        public static InputFeatureUsage<Vector3> centerEyePosition;
        public static InputFeatureUsage<Quaternion> centerEyeRotation;
    }
}
