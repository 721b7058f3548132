using System;

namespace EgoMDM.Core
{
    /// <summary>What a <see cref="BodyTracker"/> did with its input, for diagnostics and tests.</summary>
    [Serializable]
    public struct TrackerCounters
    {
        public long ticks;
        public long acceptedSamples;
        /// <summary>Samples with a NaN or infinite position, rotation or timestamp (dropped).</summary>
        public long droppedNonFinite;
        /// <summary>Samples with a position beyond BodyTracker.MaxPositionMagnitude or a timestamp beyond
        /// BodyTracker.MaxTimestampMagnitude (dropped, like non-finite ones).</summary>
        public long droppedOutOfRange;
        /// <summary>Samples dated more than BodyTracker.MaxSampleLead ahead of the newest sample (dropped unless
        /// confirmed by the ones after them).</summary>
        public long droppedAhead;
        /// <summary>Samples whose timestamp repeats their device's newest or goes back past a tick already run (dropped).</summary>
        public long droppedOutOfOrder;
        /// <summary>Samples with a zero quaternion (kept, with the device's previous rotation).</summary>
        public long zeroRotations;
        public long teleports;
        /// <summary>Ticks at which the head was untracked or gone, so the last pose was held.</summary>
        public long heldTicks;
        /// <summary>Ticks skipped after falling more than maxCatchUpTicks behind.</summary>
        public long skippedTicks;
    }
}
