// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Devices/InputDevice.cs (the members EgoMDM uses).
using System;

namespace UnityEngine.InputSystem
{
    public partial class InputDevice : InputControl
    {
        public const int InvalidDeviceId = 0;

        public bool added => throw new NotSupportedException();
        public int deviceId => throw new NotSupportedException();
        public double lastUpdateTime => throw new NotSupportedException();
    }
}
