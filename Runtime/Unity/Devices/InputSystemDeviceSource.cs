#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
using System;
using EgoMDM.Core;
using UnityEngine;
using UnityEngine.InputSystem;
using UnityEngine.InputSystem.Controls;
using UnityEngine.InputSystem.LowLevel;
using UnityEngine.InputSystem.XR;
using InputDevice = UnityEngine.InputSystem.InputDevice;
using InputSystemUsages = UnityEngine.InputSystem.CommonUsages;

namespace EgoMDM
{
    /// <summary>
    /// Reads the headset and both controllers through the Input System, as OpenXR exposes them: the HMD's
    /// <c>centerEyePosition</c>/<c>centerEyeRotation</c>, each controller's <c>devicePosition</c>/<c>deviceRotation</c>
    /// (the grip pose in OpenXR's interaction profiles, not the aim pose), <c>isTracked</c> and <c>trackingState</c>.
    /// <para>
    /// Roles are chosen every frame: the left and right controller by their <c>LeftHand</c>/<c>RightHand</c> usage
    /// (<see cref="XRControllerRoles"/>), so controllers that connect, disconnect or swap hands are followed; the
    /// headset is the most recently updated <see cref="XRHMD"/>. A headset whose proximity sensor (OpenXR's
    /// <c>userPresence</c>) says it is off the head reads as an untracked head, once the sensor has proved it works
    /// (<see cref="XRPresenceSensor"/>).
    /// </para>
    /// <para>
    /// Each reading carries the time its device last updated (<see cref="InputDevice.lastUpdateTime"/>, the Input
    /// System's clock), so a pose that did not change since the last frame keeps its time and counts as no new sample;
    /// a device that never updated takes <see cref="InputState.currentTime"/>. That clock is
    /// <c>Time.realtimeSinceStartupAsDouble</c>'s timeline, which is the time to evaluate the body at.
    /// Poses stay in the tracking space OpenXR reports them in, the local space of the XR Origin's camera floor offset
    /// (<see cref="trackingSpace"/>): the body is computed there, unaffected by locomotion moving the rig, and
    /// <see cref="HumanoidDriver.Apply"/> places it in the world with the same transform.
    /// Allocation-free after a device first appears (its presence control is looked up once).
    /// </para>
    /// </summary>
    public sealed class InputSystemDeviceSource : IDeviceSource
    {
        /// <summary>The most controllers considered in one frame; more are ignored (none exists in practice).</summary>
        public const int MaxControllers = 8;

        int _presenceDeviceId = InputDevice.InvalidDeviceId;
        ButtonControl _presence;
        XRPresenceSensor _presenceSensor;

        /// <param name="trackingSpace">The XR Origin's camera floor offset object, the space the readings are in.</param>
        public InputSystemDeviceSource(Transform trackingSpace = null)
        {
            this.trackingSpace = trackingSpace;
        }

        /// <summary>The transform whose local space the readings are in (the XR Origin's camera floor offset); null: world space.</summary>
        public Transform trackingSpace { get; set; }

        public void Read(Span<DeviceReading> readings)
        {
            double now = InputState.currentTime;
            XRHMD hmd = null;
            Span<XRControllerCandidate> candidates = stackalloc XRControllerCandidate[MaxControllers];
            Span<int> deviceIndex = stackalloc int[MaxControllers];
            int count = 0;
            var devices = InputSystem.devices;
            for (int i = 0; i < devices.Count; i++)
            {
                InputDevice device = devices[i];
                if (device is XRHMD h)
                {
                    if (hmd == null || h.lastUpdateTime > hmd.lastUpdateTime) hmd = h;
                }
                else if (device is XRController c && count < MaxControllers)
                {
                    candidates[count] = new XRControllerCandidate(HandOf(c), c.isTracked.isPressed, c.lastUpdateTime);
                    deviceIndex[count] = i;
                    count++;
                }
            }

            readings[(int)Device.Head] = ReadHead(hmd, now);
            ReadOnlySpan<XRControllerCandidate> chosen = candidates.Slice(0, count);
            int left = XRControllerRoles.Choose(chosen, XRHandUsage.Left);
            int right = XRControllerRoles.Choose(chosen, XRHandUsage.Right);
            readings[(int)Device.LeftController] = ReadController(left < 0 ? null : (TrackedDevice)devices[deviceIndex[left]], now);
            readings[(int)Device.RightController] = ReadController(right < 0 ? null : (TrackedDevice)devices[deviceIndex[right]], now);
        }

        DeviceReading ReadHead(XRHMD hmd, double now)
        {
            if (hmd == null) return DeviceReading.Disconnected(now);
            return XRReadings.Head(true, hmd.isTracked.isPressed, hmd.trackingState.ReadValue(), IsOnHead(hmd),
                hmd.centerEyePosition.ReadValue().ToVec3(), hmd.centerEyeRotation.ReadValue().ToQuat(),
                XRReadings.Timestamp(hmd.lastUpdateTime, now));
        }

        DeviceReading ReadController(TrackedDevice controller, double now)
        {
            if (controller == null) return DeviceReading.Disconnected(now);
            return XRReadings.Device(true, controller.isTracked.isPressed, controller.trackingState.ReadValue(),
                controller.devicePosition.ReadValue().ToVec3(), controller.deviceRotation.ReadValue().ToQuat(),
                XRReadings.Timestamp(controller.lastUpdateTime, now));
        }

        // OpenXR's HMD layout has a userPresence button (not public on its class, found by name once per headset);
        // XRPresenceSensor decides when to believe it.
        bool IsOnHead(XRHMD hmd)
        {
            if (hmd.deviceId != _presenceDeviceId)
            {
                _presenceDeviceId = hmd.deviceId;
                _presenceSensor.Reset();
                try
                {
                    _presence = hmd.TryGetChildControl<ButtonControl>("userPresence");
                }
                catch (InvalidOperationException)
                {
                    _presence = null; // a control of that name that is not a button: no usable sensor
                }
            }
            return _presenceSensor.IsOnHead(_presence != null, _presence != null && _presence.isPressed);
        }

        static XRHandUsage HandOf(InputDevice device)
        {
            var usages = device.usages;
            for (int i = 0; i < usages.Count; i++)
            {
                if (usages[i] == InputSystemUsages.LeftHand) return XRHandUsage.Left;
                if (usages[i] == InputSystemUsages.RightHand) return XRHandUsage.Right;
            }
            return XRHandUsage.None;
        }
    }
}
#endif
