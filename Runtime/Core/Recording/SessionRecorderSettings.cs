using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// How a <see cref="SessionRecorder"/> cuts its chunks and how often it makes them durable. An all-zero value
    /// (<c>default</c>, a fresh serialised field) means <see cref="Default"/>.
    /// </summary>
    [Serializable]
    public struct SessionRecorderSettings
    {
        /// <summary>Device samples per DEVS chunk: a full chunk is written at once.</summary>
        public int samplesPerChunk;
        /// <summary>Body frames per BODY chunk.</summary>
        public int framesPerChunk;
        /// <summary>
        /// Session seconds (the devices' clock) after which pending samples and frames are written even if their
        /// chunks are not full: what a crash can lose is bounded by this or a full chunk, whichever comes first.
        /// 0 or less: only full chunks are written.
        /// </summary>
        public double flushInterval;
        /// <summary>Force each interval's flush to the storage device (survives a power cut, costs milliseconds).</summary>
        public bool syncToDisk;

        public static SessionRecorderSettings Default => new SessionRecorderSettings
        {
            samplesPerChunk = SessionFormat.DefaultSamplesPerChunk,
            framesPerChunk = SessionFormat.DefaultFramesPerChunk,
            flushInterval = 1.0,
            syncToDisk = true,
        };
    }
}
