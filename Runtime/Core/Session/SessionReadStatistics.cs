namespace EgoMDM.Core
{
    /// <summary>
    /// The work a read took, in counts rather than time: what bounds it (session-format.md, "Reading and damage")
    /// can be tested exactly, whatever the machine.
    /// </summary>
    public readonly struct SessionReadStatistics
    {
        /// <summary>Bytes fed through the CRC table, the reader's main per-byte cost.</summary>
        public readonly long BytesChecksummed;
        /// <summary>Chunk CRCs checked (each costs the same, whatever length the chunk claims).</summary>
        public readonly long ChunkChecks;
        /// <summary>Sync markers tried while resynchronising after damage.</summary>
        public readonly long SyncCandidates;

        public SessionReadStatistics(long bytesChecksummed, long chunkChecks, long syncCandidates)
        {
            BytesChecksummed = bytesChecksummed;
            ChunkChecks = chunkChecks;
            SyncCandidates = syncCandidates;
        }

        public override string ToString() =>
            $"{BytesChecksummed} bytes checksummed, {ChunkChecks} chunk checks, {SyncCandidates} sync candidates";
    }
}
