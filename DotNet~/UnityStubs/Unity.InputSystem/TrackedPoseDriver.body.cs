// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Plugins/XR/TrackedPoseDriver.cs.
using System;

namespace UnityEngine.InputSystem.XR
{
    public partial class TrackedPoseDriver : MonoBehaviour
    {
        public InputActionProperty positionInput { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public InputActionProperty rotationInput { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public InputActionProperty trackingStateInput { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
