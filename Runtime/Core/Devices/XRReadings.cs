namespace EgoMDM.Core
{
    /// <summary>
    /// Builds the <see cref="DeviceReading"/> of one XR device from the raw values its runtime reported, the same way
    /// for every source (Input System, <c>UnityEngine.XR.InputDevices</c>, a test fake). The rules that belong to the
    /// source and not to the gatherer live here: a headset that is off the user's head is not a tracked head, and a
    /// device that is not connected reports nothing.
    /// </summary>
    public static class XRReadings
    {
        /// <summary>
        /// The head's reading. With <paramref name="userPresent"/> false (the proximity sensor says the headset was
        /// taken off) the head reads as connected but untracked with no valid pose part, so the core holds the body
        /// and restarts smoothly when the headset is back on; its last pose is still reported for diagnostics.
        /// </summary>
        public static DeviceReading Head(bool connected, bool isTracked, int inputTrackingState, bool userPresent,
            Vec3 position, Quat rotation, double timestamp)
        {
            DeviceReading r = Device(connected, isTracked, inputTrackingState, position, rotation, timestamp);
            if (r.connected && !userPresent)
            {
                r.isTracked = false;
                r.trackingState = DeviceTrackingFlags.None;
            }
            return r;
        }

        /// <summary>A controller's (or any device's) reading; a disconnected device reads as <see cref="DeviceReading.Disconnected"/>.</summary>
        public static DeviceReading Device(bool connected, bool isTracked, int inputTrackingState,
            Vec3 position, Quat rotation, double timestamp)
        {
            if (!connected) return DeviceReading.Disconnected(timestamp);
            return new DeviceReading
            {
                connected = true,
                isTracked = isTracked,
                trackingState = XRTrackingState.ToFlags(inputTrackingState),
                position = position,
                rotation = rotation,
                timestamp = timestamp,
            };
        }

        /// <summary>
        /// The timestamp of a device's reading: when its runtime last updated its state (<paramref name="lastUpdateTime"/>,
        /// on the source's clock), so an unchanged pose keeps its time and the gatherer sees no new sample; a device that
        /// never updated (time 0 or not finite) takes <paramref name="now"/>, the source's clock when the frame was read.
        /// </summary>
        public static double Timestamp(double lastUpdateTime, double now) =>
            lastUpdateTime > 0.0 && !double.IsInfinity(lastUpdateTime) ? lastUpdateTime : now;
    }
}
