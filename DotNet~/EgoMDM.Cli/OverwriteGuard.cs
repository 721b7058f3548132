using System;
using System.Collections.Generic;
using System.IO;

namespace EgoMDM.Cli
{
    /// <summary>
    /// Refuses, before anything is read or written, an output path that names one of the command's inputs (a
    /// session, a file of the model folder) or another output of the same run: writing it would destroy the input,
    /// or the first output, with no way back. Paths are compared fully resolved (relative parts, symbolic links),
    /// case-insensitively where the file system usually is (Windows, macOS).
    /// </summary>
    public static class OverwriteGuard
    {
        /// <param name="outputs">what the run will write: a label for the message (e.g. "--out") and the path</param>
        /// <param name="inputs">every file the run reads</param>
        public static void Check(string verb, IReadOnlyList<(string label, string path)> outputs, IEnumerable<string> inputs)
        {
            var read = new Dictionary<string, string>(Comparer);
            foreach (string input in inputs)
                if (!string.IsNullOrEmpty(input)) read[Identity(input)] = input;
            var written = new Dictionary<string, string>(Comparer);
            foreach ((string label, string path) in outputs)
            {
                if (string.IsNullOrEmpty(path)) continue;
                string id = Identity(path);
                if (read.TryGetValue(id, out string input))
                    throw CliError.Usage($"{verb}: {label} {path} is the input {input}; writing it would destroy the input. Choose another output path.");
                if (written.TryGetValue(id, out string other))
                    throw CliError.Usage($"{verb}: {label} {path} is also {other}; one output would overwrite the other. Choose distinct output paths.");
                written[id] = $"{label} {path}";
            }
        }

        /// <summary>The files of a model folder (none if it is not one: the loader says so).</summary>
        public static IEnumerable<string> ModelFiles(string folder)
        {
            try
            {
                return Directory.Exists(folder) ? Directory.GetFiles(folder) : Array.Empty<string>();
            }
            catch (IOException) { return Array.Empty<string>(); }
            catch (UnauthorizedAccessException) { return Array.Empty<string>(); }
        }

        static StringComparer Comparer =>
            OperatingSystem.IsWindows() || OperatingSystem.IsMacOS() ? StringComparer.OrdinalIgnoreCase : StringComparer.Ordinal;

        static string Identity(string path)
        {
            string full = Path.GetFullPath(path);
            try
            {
                FileSystemInfo target = File.ResolveLinkTarget(full, returnFinalTarget: true);
                if (target != null) return Path.GetFullPath(target.FullName);
            }
            catch (IOException) { }
            catch (UnauthorizedAccessException) { }
            return full;
        }
    }
}
