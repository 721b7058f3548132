using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// A stretch of a recording where a device reported itself untracked: from its first untracked sample to its
    /// next tracked one (<see cref="End"/> NaN while still lost at the end of the recording).
    /// </summary>
    [Serializable]
    public readonly struct TrackingLossMarker
    {
        public readonly Device Device;
        public readonly double Start;
        public readonly double End;

        public TrackingLossMarker(Device device, double start, double end)
        {
            Device = device;
            Start = start;
            End = end;
        }

        public bool IsOpen => double.IsNaN(End);

        /// <summary>The markers of a recorded session's samples, in the order they start (per device, in time).</summary>
        public static List<TrackingLossMarker> Of(Session session)
        {
            var detector = new TrackingLossDetector();
            foreach (DeviceSample s in session.samples)
                if (s.device >= 0 && s.device < DevicePose.DeviceCount) detector.Add((Device)s.device, s.pose.isTracked, s.pose.timestamp);
            return detector.Markers();
        }

        public override string ToString() =>
            FormattableString.Invariant($"{Device} lost {Start:0.###} s to {(IsOpen ? "end" : End.ToString("0.###", System.Globalization.CultureInfo.InvariantCulture) + " s")}");
    }
}
