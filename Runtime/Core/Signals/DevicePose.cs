using System;

namespace EgoMDM.Core
{
    /// <summary>The three tracked devices, in the order every array and condition block uses.</summary>
    public enum Device
    {
        Head = 0,
        LeftController = 1,
        RightController = 2,
    }

    /// <summary>
    /// One sample of a device (signals.md): world position (m), rotation (xyzw), whether the position is valid,
    /// and the sample's time (s). The rotation stays meaningful while untracked (controllers keep their IMU).
    /// </summary>
    [Serializable]
    public struct DevicePose
    {
        public Vec3 position;
        public Quat rotation;
        public bool isTracked;
        public double timestamp;

        public const int DeviceCount = 3;

        public DevicePose(Vec3 position, Quat rotation, bool isTracked, double timestamp)
        {
            this.position = position;
            this.rotation = rotation;
            this.isTracked = isTracked;
            this.timestamp = timestamp;
        }

        /// <summary>What a device reports before its first sample: untracked, at the origin, identity rotation.</summary>
        public static DevicePose Missing(double timestamp) => new DevicePose(Vec3.Zero, Quat.Identity, false, timestamp);
    }
}
