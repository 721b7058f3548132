// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Devices/TrackedDevice.cs.
using System;
using UnityEngine.InputSystem.Controls;

namespace UnityEngine.InputSystem
{
    public partial class TrackedDevice : InputDevice
    {
        public IntegerControl trackingState { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
        public ButtonControl isTracked { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
        public Vector3Control devicePosition { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
        public QuaternionControl deviceRotation { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
    }
}
