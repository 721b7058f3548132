// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/Vector3Control.cs.
namespace UnityEngine.InputSystem.Controls
{
    public partial class Vector3Control : InputControl<Vector3>
    {
    }
}
