// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Actions/InputActionType.cs.
namespace UnityEngine.InputSystem
{
    public enum InputActionType
    {
        Value,
        Button,
        PassThrough,
    }
}
