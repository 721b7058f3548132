// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/IntegerControl.cs.
namespace UnityEngine.InputSystem.Controls
{
    public partial class IntegerControl : InputControl<int>
    {
    }
}
