using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One frame of a remote player as the network carries it (network-format.md): what each of its three devices
    /// reported (connection, tracking flags, pose), a sequence number and the sender's time of the frame.
    /// The readings' own <c>timestamp</c> fields are not sent (the frame has one time) and decode as 0.
    /// </summary>
    [Serializable]
    public struct PlayerFrame
    {
        /// <summary>The sender's frame counter (wraps at 65536).</summary>
        public ushort sequence;
        /// <summary>The sender's time in <see cref="PlayerMessage.TimeStep"/> units, modulo 2^24 (wraps every
        /// 1677.7 s; the receiver unwraps it against the newest frame).</summary>
        public uint time;
        public DeviceReading head;
        public DeviceReading left;
        public DeviceReading right;

        /// <summary>The reading of <paramref name="device"/> (<see cref="Device"/> order).</summary>
        public DeviceReading this[int device]
        {
            readonly get => device == 0 ? head : device == 1 ? left : right;
            set
            {
                if (device == 0) head = value;
                else if (device == 1) left = value;
                else right = value;
            }
        }

        /// <summary>A frame of the readings (Device order; missing ones read as disconnected) at
        /// <paramref name="seconds"/> on the sender's clock.</summary>
        public static PlayerFrame From(ReadOnlySpan<DeviceReading> readings, ushort sequence, double seconds)
        {
            var f = new PlayerFrame { sequence = sequence, time = PlayerMessage.TimeOf(seconds) };
            for (int d = 0; d < DevicePose.DeviceCount; d++)
                f[d] = d < readings.Length ? readings[d] : DeviceReading.Disconnected(0);
            return f;
        }
    }
}
