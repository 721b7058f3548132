using System;

namespace EgoMDM.Core
{
    /// <summary>A document <see cref="JsonReader"/> refuses; the message names the line, column and what was wrong.</summary>
    public sealed class JsonParseException : Exception
    {
        /// <summary>1-based position of the offending character.</summary>
        public int Line { get; }
        public int Column { get; }
        /// <summary>What was wrong, without the position.</summary>
        public string Reason { get; }

        public JsonParseException(string reason, int line, int column)
            : base($"line {line}, column {column}: {reason}")
        {
            Reason = reason;
            Line = line;
            Column = column;
        }
    }
}
