namespace EgoMDM.Core
{
    /// <summary>What a reader found wrong with a session; the table in session-format.md says what it then did.</summary>
    public enum SessionDamageKind
    {
        HeaderCorrupt,
        TruncatedChunk,
        BadSync,
        BadLength,
        CrcMismatch,
        SequenceGap,
        MalformedPayload,
        InvalidValues,
        MissingMetadata,
        UnexpectedChunk,
        MissingEnd,
        CountMismatch,
        TrailingData,
    }
}
