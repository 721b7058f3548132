// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Actions/InputAction.cs.
using System;

namespace UnityEngine.InputSystem
{
    public sealed partial class InputAction
    {
        public InputAction(string name = null, InputActionType type = default, string binding = null,
            string interactions = null, string processors = null, string expectedControlType = null) => throw new NotSupportedException();
    }
}
