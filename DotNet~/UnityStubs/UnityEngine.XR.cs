// Stand-ins for UnityEngine.XR's device API (the XR module), with the overloads XRDeviceSource calls.
using System;

namespace UnityEngine.XR
{
    public enum XRNode
    {
        Head = 3,
        LeftHand = 4,
        RightHand = 5,
    }

    [Flags]
    public enum InputTrackingState : uint
    {
        None = 0,
        Position = 1 << 0,
        Rotation = 1 << 1,
    }

    public struct InputFeatureUsage<T>
    {
    }

    public struct InputDevice
    {
        public bool isValid => throw new NotSupportedException();

        public bool TryGetFeatureValue(InputFeatureUsage<bool> usage, out bool value) => throw new NotSupportedException();
        public bool TryGetFeatureValue(InputFeatureUsage<uint> usage, out uint value) => throw new NotSupportedException();
        public bool TryGetFeatureValue(InputFeatureUsage<Vector3> usage, out Vector3 value) => throw new NotSupportedException();
        public bool TryGetFeatureValue(InputFeatureUsage<Quaternion> usage, out Quaternion value) => throw new NotSupportedException();
    }

    public static class InputDevices
    {
        public static InputDevice GetDeviceAtXRNode(XRNode node) => throw new NotSupportedException();
    }

    public static class CommonUsages
    {
        public static InputFeatureUsage<bool> isTracked;
        public static InputFeatureUsage<uint> trackingState;
        public static InputFeatureUsage<Vector3> devicePosition;
        public static InputFeatureUsage<Quaternion> deviceRotation;
    }
}
