using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// An egomdm.json that describes no model this runtime can run (malformed JSON, another format or version,
    /// another layout, impossible values). The message names the file, the mismatch and the fix; Unity and the
    /// headless tools show the same text.
    /// </summary>
    public sealed class ModelManifestException : Exception
    {
        public ModelManifestException(string message) : base(message) { }
        public ModelManifestException(string message, Exception inner) : base(message, inner) { }
    }
}
