using System;

namespace EgoMDM.Core
{
    /// <summary>A recording that could not start: the folder cannot be created or written, no free file name.</summary>
    public sealed class SessionRecordingException : Exception
    {
        public SessionRecordingException(string message) : base(message) { }
        public SessionRecordingException(string message, Exception inner) : base(message, inner) { }
    }
}
