using UnityEngine;

namespace EgoMDM
{
    /// <summary>The device source a project gets by default: the Input System's when it is active, else <c>UnityEngine.XR</c>'s.</summary>
    public static class DeviceSources
    {
        /// <summary>
        /// The default source for an XR rig whose tracking space is <paramref name="trackingSpace"/> (the XR Origin's
        /// <c>CameraFloorOffsetObject</c>). Its readings are in that transform's local space, as OpenXR reports them,
        /// timed on <c>Time.realtimeSinceStartupAsDouble</c>'s timeline (the Input System's clock); pass the same
        /// transform to <see cref="HumanoidDriver.Apply"/> to place the body in the world.
        /// </summary>
        public static IDeviceSource CreateDefault(Transform trackingSpace)
        {
#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
            return new InputSystemDeviceSource(trackingSpace);
#else
            return new XRInputDevicesSource(trackingSpace);
#endif
        }
    }
}
