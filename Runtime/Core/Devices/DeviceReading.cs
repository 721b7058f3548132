using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// What one XR device reported this frame, before any rule is applied: the raw material a device source
    /// (Input System, <c>UnityEngine.XR.InputDevices</c>, a replayed session, a network stream) hands to the core.
    /// The core's gathering rules (<c>Runtime/Core/Devices</c>) turn readings into <see cref="DevicePose"/> samples:
    /// validity from the flags, monotonic timestamps, presence and hand swaps. Blittable.
    /// </summary>
    [Serializable]
    public struct DeviceReading
    {
        /// <summary>Whether the device exists at all this frame (connected, bound to its role).</summary>
        public bool connected;
        /// <summary>The runtime's <c>isTracked</c>: the device is tracked by the headset this frame.</summary>
        public bool isTracked;
        /// <summary>Which parts of the pose are valid (the runtime's tracking state).</summary>
        public DeviceTrackingFlags trackingState;
        /// <summary>Position in the tracking space the avatar lives in (m, Unity axes).</summary>
        public Vec3 position;
        /// <summary>Rotation in the same space (xyzw).</summary>
        public Quat rotation;
        /// <summary>When the runtime sampled the pose (s, the source's own clock).</summary>
        public double timestamp;

        /// <summary>A device that is not there: disconnected, untracked, at the origin with identity rotation.</summary>
        public static DeviceReading Disconnected(double timestamp) => new DeviceReading
        {
            connected = false,
            isTracked = false,
            trackingState = DeviceTrackingFlags.None,
            position = Vec3.Zero,
            rotation = Quat.Identity,
            timestamp = timestamp,
        };
    }
}
