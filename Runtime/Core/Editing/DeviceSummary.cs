using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>One device of a session as the importer's inspector shows it: what the recording said about it and
    /// what its samples show (count, measured rate, where it was untracked).</summary>
    public sealed class DeviceSummary
    {
        /// <summary>Device id (signals.md order: 0 head, 1 left, 2 right).</summary>
        public int Id;
        /// <summary>The runtime's name as recorded, or "device n" when the recording named none.</summary>
        public string Name;
        /// <summary>Nominal rate the recording claimed (Hz; 0 = unknown).</summary>
        public float NominalRate;
        public int SampleCount;
        /// <summary>Samples per second over the device's own first-to-last span (0 for fewer than two samples).</summary>
        public double MeasuredRate;
        /// <summary>Where the device was untracked, in session seconds; a loss still open at the end ends there.</summary>
        public List<TimeRange> Untracked = new List<TimeRange>();

        /// <summary>Seconds untracked in all.</summary>
        public double UntrackedSeconds
        {
            get
            {
                double s = 0;
                foreach (TimeRange r in Untracked) s += r.Duration;
                return s;
            }
        }
    }
}
