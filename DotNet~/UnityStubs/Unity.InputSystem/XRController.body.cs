// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Plugins/XR/GenericXRDevice.cs (XRController).
namespace UnityEngine.InputSystem.XR
{
    public partial class XRController : TrackedDevice
    {
    }
}
