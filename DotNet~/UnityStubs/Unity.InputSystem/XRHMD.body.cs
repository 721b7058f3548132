// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Plugins/XR/GenericXRDevice.cs (XRHMD).
using System;
using UnityEngine.InputSystem.Controls;

namespace UnityEngine.InputSystem.XR
{
    public partial class XRHMD : TrackedDevice
    {
        public Vector3Control centerEyePosition { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
        public QuaternionControl centerEyeRotation { get => throw new NotSupportedException(); protected set => throw new NotSupportedException(); }
    }
}
