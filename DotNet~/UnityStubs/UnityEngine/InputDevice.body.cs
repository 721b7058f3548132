using System;

namespace UnityEngine.XR
{
    public partial struct InputDevice
    {
        public bool TryGetFeatureValue(InputFeatureUsage<InputTrackingState> usage, out InputTrackingState value) => throw new NotSupportedException();
    }
}
