namespace EgoMDM.Core
{
    /// <summary>An intact chunk (correct CRC) as the reader met it: lets tools and tests see what was recovered.</summary>
    public readonly struct SessionChunkInfo
    {
        public readonly long Offset;
        public readonly uint Type;
        public readonly uint Sequence;
        public readonly int PayloadLength;
        /// <summary>False when the chunk was skipped (unknown type) or dropped (malformed, duplicate).</summary>
        public readonly bool Used;

        public SessionChunkInfo(long offset, uint type, uint sequence, int payloadLength, bool used)
        {
            Offset = offset;
            Type = type;
            Sequence = sequence;
            PayloadLength = payloadLength;
            Used = used;
        }

        public override string ToString() => $"{SessionFormat.TypeName(Type)} #{Sequence} at {Offset} ({PayloadLength} B{(Used ? "" : ", unused")})";
    }
}
