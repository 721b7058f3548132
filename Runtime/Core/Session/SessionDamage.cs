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

        public SessionDamage(SessionDamageKind kind, long offset, long length, long sequence, string message)
        {
            Kind = kind;
            Offset = offset;
            Length = length;
            Sequence = sequence;
            Message = message;
        }

        public override string ToString() =>
            $"{Kind} at byte {Offset}" + (Length > 0 ? $" (+{Length})" : "") + (Sequence >= 0 ? $", chunk #{Sequence}" : "") + ": " + Message;
    }
}
