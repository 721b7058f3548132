using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>What <see cref="SessionReader"/> recovered and what it found wrong.</summary>
    public sealed class SessionReadResult
    {
        public Session Session { get; }
        public List<SessionDamage> Damage { get; }
        /// <summary>Every chunk with a correct CRC, in file order.</summary>
        public List<SessionChunkInfo> Chunks { get; }
        public ushort MinorVersion { get; }
        /// <summary>Intact chunks of a type this reader does not know (newer writers); skipped, not damage.</summary>
        public int SkippedUnknownChunks { get; }

        /// <summary>The work the read took (bytes checksummed, chunk checks), for tests and tools.</summary>
        public SessionReadStatistics Statistics { get; }

        public bool IsClean => Damage.Count == 0;

        public SessionReadResult(Session session, List<SessionDamage> damage, List<SessionChunkInfo> chunks,
            ushort minorVersion, int skippedUnknownChunks, SessionReadStatistics statistics = default)
        {
            Statistics = statistics;
            Session = session;
            Damage = damage;
            Chunks = chunks;
            MinorVersion = minorVersion;
            SkippedUnknownChunks = skippedUnknownChunks;
        }

        public bool HasDamage(SessionDamageKind kind)
        {
            for (int i = 0; i < Damage.Count; i++)
                if (Damage[i].Kind == kind) return true;
            return false;
        }
    }
}
