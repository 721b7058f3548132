using System;
using EgoMDM.Core;
using UnityEngine;
using UnityEngine.XR;

namespace EgoMDM
{
    /// <summary>
    /// The fallback <see cref="IDeviceSource"/>, for projects without the Input System: the headset and both
    /// controllers read from <see cref="InputDevices"/> at their <see cref="XRNode"/>s (head, left hand, right hand),
    /// which the XR runtime rebinds when controllers connect, disconnect or swap hands. Poses stay in the tracking
    /// space the runtime reports them in, the local space of the XR Origin's camera floor offset
    /// (<see cref="trackingSpace"/>); <see cref="HumanoidDriver.Apply"/> places the body in the world with the same
    /// transform. <c>UnityEngine.XR</c> has no per-device sample time, so every reading of a frame carries
    /// the moment it was read, on the clock the Input System also uses (<see cref="Time.realtimeSinceStartupAsDouble"/>).
    /// The headset's proximity sensor (<see cref="CommonUsages.userPresence"/>) makes a headset taken off an untracked
    /// head, once the sensor has proved it works (<see cref="XRPresenceSensor"/>). Allocation-free.
    /// </summary>
    public sealed class XRInputDevicesSource : IDeviceSource
    {
        /// <param name="trackingSpace">The XR Origin's camera floor offset object, the space the readings are in.</param>
        public XRInputDevicesSource(Transform trackingSpace = null)
        {
            this.trackingSpace = trackingSpace;
        }

        /// <summary>The transform whose local space the readings are in (the XR Origin's camera floor offset); null: world space.</summary>
        public Transform trackingSpace { get; set; }

        XRPresenceSensor _presence;
        bool _hadHead;

        public void Read(Span<DeviceReading> readings)
        {
            double now = Time.realtimeSinceStartupAsDouble;
            InputDevice head = InputDevices.GetDeviceAtXRNode(XRNode.Head);
            if (head.isValid != _hadHead) _presence.Reset();
            _hadHead = head.isValid;
            readings[(int)Device.Head] = Read(head, now, true, ref _presence);
            readings[(int)Device.LeftController] = Read(InputDevices.GetDeviceAtXRNode(XRNode.LeftHand), now, false, ref _presence);
            readings[(int)Device.RightController] = Read(InputDevices.GetDeviceAtXRNode(XRNode.RightHand), now, false, ref _presence);
        }

        /// <summary>
        /// One device's reading in its runtime's tracking space. A device that is not valid reads as disconnected;
        /// a feature the device lacks reads as not tracked (position, rotation). For the head,
        /// <paramref name="presence"/> decides whether its userPresence feature is believed.
        /// </summary>
        public static DeviceReading Read(InputDevice device, double timestamp, bool isHead, ref XRPresenceSensor presence)
        {
            if (!device.isValid) return DeviceReading.Disconnected(timestamp);
            bool isTracked = device.TryGetFeatureValue(CommonUsages.isTracked, out bool tracked) && tracked;
            int state = device.TryGetFeatureValue(CommonUsages.trackingState, out InputTrackingState s) ? (int)s : 0;
            Vector3 position = Vector3.zero;
            Quaternion rotation = Quaternion.identity;
            if (isHead)
            {
                if (!device.TryGetFeatureValue(CommonUsages.centerEyePosition, out position))
                    device.TryGetFeatureValue(CommonUsages.devicePosition, out position);
                if (!device.TryGetFeatureValue(CommonUsages.centerEyeRotation, out rotation))
                    device.TryGetFeatureValue(CommonUsages.deviceRotation, out rotation);
                bool hasSensor = device.TryGetFeatureValue(CommonUsages.userPresence, out bool onHead);
                bool present = presence.IsOnHead(hasSensor, onHead);
                return XRReadings.Head(true, isTracked, state, present, position.ToVec3(), rotation.ToQuat(), timestamp);
            }
            // devicePosition/deviceRotation are the grip pose under OpenXR's interaction profiles.
            device.TryGetFeatureValue(CommonUsages.devicePosition, out position);
            device.TryGetFeatureValue(CommonUsages.deviceRotation, out rotation);
            return XRReadings.Device(true, isTracked, state, position.ToVec3(), rotation.ToQuat(), timestamp);
        }
    }
}
