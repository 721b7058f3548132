// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/InputControl.cs (the members EgoMDM uses).
using System;
using UnityEngine.InputSystem.Utilities;

namespace UnityEngine.InputSystem
{
    public abstract partial class InputControl
    {
        protected InputControl() { }

        public ReadOnlyArray<InternedString> usages => throw new NotSupportedException();

        public TControl TryGetChildControl<TControl>(string path) where TControl : InputControl => throw new NotSupportedException();
    }

    public abstract partial class InputControl<TValue> : InputControl where TValue : struct
    {
        public TValue ReadValue() => throw new NotSupportedException();
    }
}
