using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// A recorded session's device samples as a headset's frames, for streaming it as a remote player (the netsim
    /// verb, the RemotePlayers sample): the samples of one timestamp form a frame, a device without one keeps its last
    /// reading; an untracked sample reads as rotation only, as a runtime reports a controller that lost its position.
    /// Built once (allocates); reading a frame allocates nothing.
    /// </summary>
    public sealed class SessionFrames
    {
        readonly double[] _times;
        readonly DeviceReading[] _readings;

        public SessionFrames(Session session)
        {
            if (session == null) throw new ArgumentNullException(nameof(session));
            var order = new List<DeviceSample>(session.samples);
            // Stable (by recorded index on ties): within one time the later sample of a device wins, as recorded.
            var recorded = new int[order.Count];
            var keys = new double[order.Count];
            for (int i = 0; i < order.Count; i++) { recorded[i] = i; keys[i] = order[i].pose.timestamp; }
            Array.Sort(recorded, (a, b) => keys[a] != keys[b] ? keys[a].CompareTo(keys[b]) : a.CompareTo(b));
            var sorted = new List<DeviceSample>(order.Count);
            foreach (int i in recorded) sorted.Add(order[i]);
            order = sorted;
            var times = new List<double>();
            var readings = new List<DeviceReading>();
            var current = new DeviceReading[DevicePose.DeviceCount];
            for (int d = 0; d < current.Length; d++) current[d] = DeviceReading.Disconnected(0);
            for (int i = 0; i < order.Count;)
            {
                double t = order[i].pose.timestamp;
                if (double.IsNaN(t) || double.IsInfinity(t)) { i++; continue; }
                for (; i < order.Count && order[i].pose.timestamp == t; i++)
                {
                    DeviceSample s = order[i];
                    if (s.device < 0 || s.device >= DevicePose.DeviceCount) continue;
                    current[s.device] = new DeviceReading
                    {
                        connected = true,
                        isTracked = s.pose.isTracked,
                        trackingState = s.pose.isTracked ? DeviceTrackingFlags.PositionAndRotation : DeviceTrackingFlags.Rotation,
                        position = s.pose.position,
                        rotation = s.pose.rotation,
                        timestamp = t,
                    };
                }
                times.Add(t);
                readings.AddRange(current);
            }
            _times = times.ToArray();
            _readings = readings.ToArray();
        }

        public int Count => _times.Length;
        /// <summary>Time of the first frame (NaN without frames).</summary>
        public double StartTime => _times.Length > 0 ? _times[0] : double.NaN;
        /// <summary>Time from the first frame to one frame interval past the last (0 without frames).</summary>
        public double Duration => _times.Length > 1 ? (_times[_times.Length - 1] - _times[0]) * _times.Length / (_times.Length - 1) : 0;

        public double Time(int frame) => _times[frame];

        /// <summary>The three readings of a frame (Device order), stamped with its time.</summary>
        public ReadOnlySpan<DeviceReading> Readings(int frame) => new ReadOnlySpan<DeviceReading>(_readings, frame * DevicePose.DeviceCount, DevicePose.DeviceCount);

        /// <summary>The last frame at or before <paramref name="time"/> (-1 before the first).</summary>
        public int FrameAt(double time)
        {
            int i = Array.BinarySearch(_times, time);
            return i >= 0 ? i : ~i - 1;
        }
    }
}
