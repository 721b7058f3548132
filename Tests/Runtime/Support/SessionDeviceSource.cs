using System;
using System.Collections.Generic;
using EgoMDM.Core;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// Replays a session's device samples as readings, the reference the Input System path is compared with: at
    /// <see cref="AdvanceTo"/>(t) each device reports its newest sample dated at or before t, exactly as the fake
    /// devices of <see cref="FakeXRRig"/> do after being fed the same samples. Readings are in tracking space.
    /// </summary>
    sealed class SessionDeviceSource : IDeviceSource
    {
        readonly DeviceSample[] _samples;   // sorted by time
        readonly DevicePose[] _latest = new DevicePose[DevicePose.DeviceCount];
        readonly bool[] _seen = new bool[DevicePose.DeviceCount];
        int _next;
        double _now;

        public SessionDeviceSource(DeviceSample[] samplesByTime) { _samples = samplesByTime; }

        public void AdvanceTo(double time)
        {
            _now = time;
            while (_next < _samples.Length && _samples[_next].pose.timestamp <= time)
            {
                DeviceSample s = _samples[_next++];
                _latest[s.device] = s.pose;
                _seen[s.device] = true;
            }
        }

        public void Read(Span<DeviceReading> readings)
        {
            for (int d = 0; d < DevicePose.DeviceCount; d++)
                readings[d] = _seen[d] ? ReadingOf(_latest[d]) : DeviceReading.Disconnected(_now);
        }

        /// <summary>OpenXR's tracking state for a sample: position and rotation when tracked, the IMU's rotation only when not.</summary>
        public static int TrackingStateOf(bool isTracked) => isTracked ? 3 : 2;

        /// <summary>What a source must read from a device fed <paramref name="pose"/>.</summary>
        public static DeviceReading ReadingOf(in DevicePose pose) =>
            XRReadings.Device(true, pose.isTracked, TrackingStateOf(pose.isTracked), pose.position, pose.rotation, pose.timestamp);

        /// <summary>
        /// The session's samples sorted by time (stable, so same-time samples keep their order), shifted by
        /// <paramref name="offset"/>. Sessions hold the model's controller frames; a headset reports grip poses, so each
        /// controller sample is turned back into the grip pose <see cref="GripToWrist.For"/>(<paramref name="profile"/>)
        /// maps onto it: a body with that profile (the prefab's is Generic) gives the tracker the session's own samples.
        /// </summary>
        public static DeviceSample[] SortedSamples(Session session, double offset, ControllerProfile profile = ControllerProfile.Generic)
        {
            GripToWrist grip = GripToWrist.For(profile);
            var list = new List<DeviceSample>(session.samples.Length);
            for (int i = 0; i < session.samples.Length; i++)
            {
                DeviceSample s = session.samples[i];
                if (s.device < 0 || s.device >= DevicePose.DeviceCount) continue;
                s.pose = grip.Inverse((Device)s.device, s.pose);
                s.pose.timestamp += offset;
                list.Add(s);
            }
            var indexed = new List<KeyValuePair<int, DeviceSample>>(list.Count);
            for (int i = 0; i < list.Count; i++) indexed.Add(new KeyValuePair<int, DeviceSample>(i, list[i]));
            indexed.Sort((a, b) =>
            {
                int c = a.Value.pose.timestamp.CompareTo(b.Value.pose.timestamp);
                return c != 0 ? c : a.Key.CompareTo(b.Key);
            });
            var sorted = new DeviceSample[indexed.Count];
            for (int i = 0; i < sorted.Length; i++) sorted[i] = indexed[i].Value;
            return sorted;
        }
    }
}
