// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/InputSystem.cs (the members EgoMDM and its tests use).
using System;
using UnityEngine.InputSystem.Layouts;
using UnityEngine.InputSystem.Utilities;

namespace UnityEngine.InputSystem
{
    public static partial class InputSystem
    {
        public static ReadOnlyArray<InputDevice> devices => throw new NotSupportedException();

        public static void RegisterLayout(string json, string name = null, InputDeviceMatcher? matches = null) => throw new NotSupportedException();
        public static InputDevice AddDevice(string layout, string name = null, string variants = null) => throw new NotSupportedException();
        public static TDevice AddDevice<TDevice>(string name = null) where TDevice : InputDevice => throw new NotSupportedException();
        public static void RemoveDevice(InputDevice device) => throw new NotSupportedException();
        public static void SetDeviceUsage(InputDevice device, InternedString usage) => throw new NotSupportedException();
        public static void Update() => throw new NotSupportedException();
    }
}
