using System;

namespace EgoMDM.Onnx
{
    /// <summary>
    /// A model folder that cannot be used: missing file, malformed egomdm.json, a graph whose inputs or outputs do
    /// not match the JSON, or a file whose SHA-256 differs. The message names the mismatch and how to fix it.
    /// </summary>
    public sealed class ModelLoadException : Exception
    {
        public ModelLoadException(string message) : base(message) { }
        public ModelLoadException(string message, Exception inner) : base(message, inner) { }
    }
}
