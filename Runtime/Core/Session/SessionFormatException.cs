using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Raised only for input that is not a session this reader can read (wrong magic, unknown major version);
    /// damaged sessions never raise, they are reported as <see cref="SessionDamage"/> findings.
    /// </summary>
    public sealed class SessionFormatException : Exception
    {
        public SessionFormatException(string message) : base(message) { }
    }
}
