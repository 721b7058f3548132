// Stand-ins for UnityEngine.XR's device API (the XR module), with the overloads XRDeviceSource calls.
// The API database records names and kinds but not types: field and parameter types here follow the Script
// Reference pages (e.g. https://docs.unity.com/en-us/engine/6000.5/script-reference/unityengine/xr/commonusages/trackingstate
// shows trackingState is an InputFeatureUsage<InputTrackingState>, read by the InputTrackingState overload of
// TryGetFeatureValue: CommonUsages.body.cs, InputDevice.body.cs).
using System;

namespace UnityEngine.XR
{
    public enum XRNode
    {
        Head = 3,
        LeftHand = 4,
        RightHand = 5,
    }

    public partial struct InputFeatureUsage<T>
    {
    }

    public partial struct InputDevice
    {
        public bool isValid => throw new NotSupportedException();

        public bool TryGetFeatureValue(InputFeatureUsage<bool> usage, out bool value) => throw new NotSupportedException();
        public bool TryGetFeatureValue(InputFeatureUsage<Vector3> usage, out Vector3 value) => throw new NotSupportedException();
        public bool TryGetFeatureValue(InputFeatureUsage<Quaternion> usage, out Quaternion value) => throw new NotSupportedException();
    }

    public static partial class InputDevices
    {
        public static InputDevice GetDeviceAtXRNode(XRNode node) => throw new NotSupportedException();
    }

    public static partial class CommonUsages
    {
        public static InputFeatureUsage<bool> isTracked;
        public static InputFeatureUsage<Vector3> devicePosition;
        public static InputFeatureUsage<Quaternion> deviceRotation;
    }
}
