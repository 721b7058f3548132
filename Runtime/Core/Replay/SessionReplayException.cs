using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// A session that cannot be replayed (a corrupt time span, no head samples, no ground truth where metrics
    /// were asked for), or a replay asked for a frame it does not have. The message names the problem and what to do.
    /// </summary>
    public sealed class SessionReplayException : Exception
    {
        public SessionReplayException(string message) : base(message) { }
    }
}
