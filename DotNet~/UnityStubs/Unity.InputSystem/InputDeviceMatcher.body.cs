// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Devices/InputDeviceMatcher.cs (a parameter type of RegisterLayout).
namespace UnityEngine.InputSystem.Layouts
{
    public partial struct InputDeviceMatcher
    {
    }
}
