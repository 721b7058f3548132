using System;

namespace EgoMDM.Core
{
    /// <summary>What a <see cref="RemotePlayerReceiver"/> did with the messages it was given and the reads it
    /// answered. Every refused message is counted under exactly one reason.</summary>
    [Serializable]
    public struct RemotePlayerCounters
    {
        /// <summary>Messages handed to <see cref="RemotePlayerReceiver.Receive"/>.</summary>
        public long received;
        /// <summary>Frames taken into the jitter buffer.</summary>
        public long acceptedFrames;
        /// <summary>Body messages read (a repeat of the current revision included).</summary>
        public long acceptedBodies;
        /// <summary>Times the body changed (a new revision, or the first).</summary>
        public long bodyChanges;

        public long truncated;
        public long oversized;
        public long wrongVersion;
        public long unknownKind;
        public long badChecksum;
        public long invalidValue;
        /// <summary>A frame already in the buffer (same sequence or same time).</summary>
        public long duplicates;
        /// <summary>A frame dated at or before the playback time: it came too late to be played.</summary>
        public long late;
        /// <summary>A frame dated far from the sender's estimated clock (or a non-finite arrival time), not (yet)
        /// confirmed as a jump of the sender's clock.</summary>
        public long timeOutOfRange;
        /// <summary>Frames pushed out of a full buffer (oldest first).</summary>
        public long overflow;
        /// <summary>Times the stream was re-anchored on a confirmed jump of the sender's clock.</summary>
        public long resyncs;

        /// <summary>Reads that interpolated between two frames.</summary>
        public long interpolatedReads;
        /// <summary>Reads past the newest frame, within the extrapolation limit.</summary>
        public long extrapolatedReads;
        /// <summary>Reads past the extrapolation limit: the devices were reported untracked.</summary>
        public long gapReads;

        /// <summary>All refused messages.</summary>
        public readonly long Dropped =>
            truncated + oversized + wrongVersion + unknownKind + badChecksum + invalidValue + duplicates + late + timeOutOfRange;
    }
}
