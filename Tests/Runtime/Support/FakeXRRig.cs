#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
using EgoMDM.Core;
using UnityEngine;
using UnityEngine.InputSystem;
using UnityEngine.InputSystem.Controls;
using UnityEngine.InputSystem.XR;
using InputSystemUsages = UnityEngine.InputSystem.CommonUsages;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// A headset and two controllers made with the Input System's generic XR layouts (what OpenXR's devices derive
    /// from), the headset with OpenXR's <c>userPresence</c> button, fed through an <see cref="InputTestFixture"/> so
    /// that every value arrives as a state event at a given time, as the runtime's would.
    /// </summary>
    sealed class FakeXRRig
    {
        public const string HeadsetLayout = "EgoMDMTestHMD";

        // OpenXR's HMD (UnityEngine.XR.OpenXR.Input.OpenXRHmd) is an XRHMD with a UserPresence button.
        const string HeadsetLayoutJson = "{ \"name\": \"" + HeadsetLayout + "\", \"extend\": \"XRHMD\", " +
                                         "\"controls\": [ { \"name\": \"userPresence\", \"layout\": \"Button\" } ] }";

        readonly InputTestFixture _input;

        public XRHMD head { get; private set; }
        public XRController left { get; private set; }
        public XRController right { get; private set; }
        public ButtonControl userPresence { get; private set; }

        public FakeXRRig(InputTestFixture input)
        {
            _input = input;
            InputSystem.RegisterLayout(HeadsetLayoutJson);
            head = (XRHMD)InputSystem.AddDevice(HeadsetLayout);
            userPresence = head.TryGetChildControl<ButtonControl>("userPresence");
            left = AddController(InputSystemUsages.LeftHand);
            right = AddController(InputSystemUsages.RightHand);
        }

        public static XRController AddController(UnityEngine.InputSystem.Utilities.InternedString usage)
        {
            var controller = InputSystem.AddDevice<XRController>();
            InputSystem.SetDeviceUsage(controller, usage);
            return controller;
        }

        public TrackedDevice Of(Device device) =>
            device == Device.Head ? head : device == Device.LeftController ? (TrackedDevice)left : right;

        /// <summary>Feeds one sample to its device, every control stamped with the sample's time.</summary>
        public void Feed(Device device, in DevicePose pose)
        {
            double t = pose.timestamp;
            _input.currentTime = t;
            TrackedDevice d = Of(device);
            if (d == null) return;
            if (d is XRHMD hmd)
            {
                _input.Set(hmd.centerEyePosition, pose.position.ToVector3(), t);
                _input.Set(hmd.centerEyeRotation, pose.rotation.ToQuaternion(), t);
            }
            else
            {
                _input.Set(d.devicePosition, pose.position.ToVector3(), t);
                _input.Set(d.deviceRotation, pose.rotation.ToQuaternion(), t);
            }
            _input.Set(d.trackingState, SessionDeviceSource.TrackingStateOf(pose.isTracked), t);
            _input.Set(d.isTracked, pose.isTracked ? 1f : 0f, t);
        }

        /// <summary>Puts the headset on (presence pressed) or takes it off, at <paramref name="time"/>.</summary>
        public void SetPresence(bool onHead, double time)
        {
            _input.currentTime = time;
            if (onHead) _input.Press(userPresence, time);
            else _input.Release(userPresence, time);
        }

        public void Disconnect(Device device)
        {
            TrackedDevice d = Of(device);
            if (d == null) return;
            InputSystem.RemoveDevice(d);
            if (device == Device.Head) head = null;
            else if (device == Device.LeftController) left = null;
            else right = null;
        }
    }
}
#endif
