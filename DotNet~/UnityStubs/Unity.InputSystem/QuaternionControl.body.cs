// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/QuaternionControl.cs.
namespace UnityEngine.InputSystem.Controls
{
    public partial class QuaternionControl : InputControl<Quaternion>
    {
    }
}
