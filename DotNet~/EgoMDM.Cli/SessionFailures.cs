using System.Collections.Generic;
using System.IO;

namespace EgoMDM.Cli
{
    /// <summary>
    /// Sessions of a batch (eval, demo) that could not be used, with the reason: one bad file in a folder is
    /// reported and skipped, the others still give their table and outputs, and the run exits non-zero at the end.
    /// </summary>
    public sealed class SessionFailures
    {
        readonly List<(string file, string reason)> _items = new List<(string file, string reason)>();

        public IReadOnlyList<(string file, string reason)> Items => _items;
        public int Count => _items.Count;

        public void Add(string file, CliError error)
        {
            string reason = error.Message;
            // The messages of the session readers start with the path or the name; the report names the file once.
            foreach (string prefix in new[] { file + ": ", SessionFiles.NameOf(file) + ": " })
                if (reason.StartsWith(prefix, System.StringComparison.Ordinal)) { reason = reason.Substring(prefix.Length); break; }
            _items.Add((file, reason));
        }

        /// <summary>Writes the list (nothing when empty) and returns the exit code the run ends with.</summary>
        public int Report(TextWriter err, string verb, int total)
        {
            if (_items.Count == 0) return ExitCode.Ok;
            err.WriteLine($"egomdm {verb}: {_items.Count} of {total} session(s) failed and were left out:");
            foreach ((string file, string reason) in _items) err.WriteLine($"  {file}: {reason}");
            return ExitCode.Input;
        }
    }
}
