using System;
using System.Collections.Generic;
using EgoMDM.Core;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// When the play-mode tests evaluate a body while they play a session: at each distinct sample time from the
    /// moment every device has reported once. Engine-free and shared with DotNet~/EgoMDM.Runtime.Tests, whose
    /// headless golden (HeadlessPoseGolden) must follow exactly the schedule the play-mode parity test plays.
    /// </summary>
    static class PlaybackSchedule
    {
        /// <summary>Distinct sample times from the moment every device has reported once, at most <paramref name="count"/>.</summary>
        public static List<double> StepTimes(DeviceSample[] samples, int count)
        {
            var first = new double[DevicePose.DeviceCount];
            for (int d = 0; d < first.Length; d++) first[d] = double.NaN;
            foreach (DeviceSample s in samples)
                if (double.IsNaN(first[s.device])) first[s.device] = s.pose.timestamp;
            double start = Math.Max(first[0], Math.Max(first[1], first[2]));
            var times = new List<double>();
            foreach (DeviceSample s in samples)
            {
                double t = s.pose.timestamp;
                if (t < start || (times.Count > 0 && t == times[times.Count - 1])) continue;
                times.Add(t);
                if (times.Count == count) break;
            }
            return times;
        }
    }
}
