// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Actions/InputActionProperty.cs.
using System;

namespace UnityEngine.InputSystem
{
    public partial struct InputActionProperty
    {
        public InputActionProperty(InputAction action) => throw new NotSupportedException();
    }
}
