// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/ButtonControl.cs and AxisControl.cs.
using System;

namespace UnityEngine.InputSystem.Controls
{
    public partial class AxisControl : InputControl<float>
    {
    }

    public partial class ButtonControl : AxisControl
    {
        public bool isPressed => throw new NotSupportedException();
    }
}
