using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The model's 60 Hz tick times <c>origin + k / 60</c> (signals.md). Computed from the tick index rather than
    /// accumulated, so a long session does not drift from the trainer's frame times.
    /// </summary>
    [Serializable]
    internal struct TickClock
    {
        public const int Rate = 60;
        public const double Dt = 1.0 / Rate;

        public double origin;
        /// <summary>Index of the next tick to produce.</summary>
        public long nextIndex;

        public TickClock(double origin) { this.origin = origin; nextIndex = 0; }

        public double TimeOf(long index) => origin + index / (double)Rate;

        public double NextTime => TimeOf(nextIndex);

        /// <summary>
        /// Yields the next tick time if it is not later than <paramref name="now"/> (typically the newest sample's
        /// time) and advances; call in a loop to catch up after a slow frame.
        /// </summary>
        public bool TryAdvance(double now, out double tickTime)
        {
            tickTime = TimeOf(nextIndex);
            if (!(tickTime <= now)) return false;
            nextIndex++;
            return true;
        }
    }
}
