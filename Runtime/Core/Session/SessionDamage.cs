namespace EgoMDM.Core
{
    /// <summary>One finding of the session reader: where the damage is and what was lost.</summary>
    public readonly struct SessionDamage
    {
        public readonly SessionDamageKind Kind;
        /// <summary>Byte offset in the file where the damage starts (a chunk start for chunk-level findings).</summary>
        public readonly long Offset;
        /// <summary>Bytes affected (skipped while resynchronising, or the chunk's size); 0 when not a byte range.</summary>
        public readonly long Length;
        /// <summary>The sequence number the affected chunk carries or should carry; -1 when no chunk is concerned.</summary>
        public readonly long Sequence;
        public readonly string Message;
        /// <summary>
        /// The type of the affected chunk (<see cref="SessionFormat.TypeDevices"/>, ...) as its header names it; 0 when
        /// no header could be read or it names no known type.
        /// </summary>
        public readonly uint ChunkType;
        /// <summary>
        /// Device samples lost with this finding; -1 when unknown. Exact for dropped records; for a chunk lost
        /// whole, the count its own record table claims (its CRC failed, so that is the writer's word at best).
        /// </summary>
        public readonly long LostSamples;
        /// <summary>Body frames lost with this finding, as <see cref="LostSamples"/>; -1 when unknown.</summary>
        public readonly long LostFrames;
        /// <summary>
        /// Time (s) of the last recovered sample before the loss (of the body frames for a BODY chunk); NaN when
        /// nothing was recovered before it or the finding loses no timed data.
        /// </summary>
        public readonly double LostFrom;
        /// <summary>Time (s) of the first recovered sample after the loss; NaN when nothing follows it.</summary>
        public readonly double LostTo;

        public SessionDamage(SessionDamageKind kind, long offset, long length, long sequence, string message)
            : this(kind, offset, length, sequence, message, 0, -1, -1, double.NaN, double.NaN) { }

        public SessionDamage(SessionDamageKind kind, long offset, long length, long sequence, string message,
            uint chunkType, long lostSamples, long lostFrames, double lostFrom, double lostTo)
        {
            Kind = kind;
            Offset = offset;
            Length = length;
            Sequence = sequence;
            Message = message;
            ChunkType = chunkType;
            LostSamples = lostSamples;
            LostFrames = lostFrames;
            LostFrom = lostFrom;
            LostTo = lostTo;
        }

        public override string ToString() =>
            $"{Kind} at byte {Offset}" + (Length > 0 ? $" (+{Length})" : "") + (Sequence >= 0 ? $", chunk #{Sequence}" : "") + ": " + Message;
    }
}
