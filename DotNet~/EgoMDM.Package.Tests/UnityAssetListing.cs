using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Text;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Which files of the package Unity imports: the same rules as Tools~/generate_metas.py (keep them in step).
    /// Hidden names and names ending in '~' are skipped by Unity, except the contents of Samples~, which the Package
    /// Manager copies into a project; bin/ and obj/ are build outputs; git-ignored paths are never committed.
    /// </summary>
    public static class UnityAssetListing
    {
        public const string SamplesFolder = "Samples~";

        public static bool IsUnityVisible(string relativePath)
        {
            string[] parts = relativePath.Split('/');
            for (int i = 0; i < parts.Length; i++)
            {
                string name = parts[i];
                if (name.StartsWith(".", StringComparison.Ordinal)) return false;
                if ((name == "bin" || name == "obj") && i < parts.Length - 1) return false;
                if (name.EndsWith("~", StringComparison.Ordinal) &&
                    !(i == 0 && name == SamplesFolder && parts.Length > 1)) return false;
            }
            return true;
        }

        /// <summary>
        /// Files git would commit (tracked plus untracked, not ignored) relative to <paramref name="root"/> with '/'
        /// separators; a plain directory walk where git or a repository is absent.
        /// </summary>
        public static List<string> CandidateFiles(string root)
        {
            var fromGit = TryGitFiles(root);
            var files = fromGit ?? WalkFiles(root);
            files.Sort(StringComparer.Ordinal);
            return files;
        }

        static List<string> TryGitFiles(string root)
        {
            try
            {
                var psi = new ProcessStartInfo("git", "ls-files -z --cached --others --exclude-standard")
                {
                    WorkingDirectory = root,
                    RedirectStandardOutput = true,
                    RedirectStandardError = true,
                    UseShellExecute = false,
                    StandardOutputEncoding = Encoding.UTF8,
                };
                using (var p = Process.Start(psi))
                {
                    string output = p.StandardOutput.ReadToEnd();
                    p.StandardError.ReadToEnd();
                    p.WaitForExit();
                    if (p.ExitCode != 0) return null;
                    // A folder that is not the repository's top level would list paths relative to itself anyway.
                    var set = new HashSet<string>(StringComparer.Ordinal);
                    foreach (string entry in output.Split('\0'))
                        if (entry.Length > 0 && File.Exists(Path.Combine(root, entry))) set.Add(entry);
                    return new List<string>(set);
                }
            }
            catch (Exception e) when (e is System.ComponentModel.Win32Exception || e is InvalidOperationException)
            {
                return null;
            }
        }

        static List<string> WalkFiles(string root)
        {
            var list = new List<string>();
            var pending = new Stack<string>();
            pending.Push(root);
            while (pending.Count > 0)
            {
                string dir = pending.Pop();
                foreach (string f in Directory.GetFiles(dir))
                    list.Add(Path.GetRelativePath(root, f).Replace(Path.DirectorySeparatorChar, '/'));
                foreach (string d in Directory.GetDirectories(dir))
                {
                    string name = Path.GetFileName(d);
                    if (name.StartsWith(".", StringComparison.Ordinal) || name == "bin" || name == "obj") continue;
                    pending.Push(d);
                }
            }
            return list;
        }

        /// <summary>Unity-visible assets (files and the folders holding them) and the .meta files among the candidates.</summary>
        public static void Split(IEnumerable<string> candidates, out SortedDictionary<string, bool> assetsIsFolder,
            out SortedSet<string> metas)
        {
            assetsIsFolder = new SortedDictionary<string, bool>(StringComparer.Ordinal);
            metas = new SortedSet<string>(StringComparer.Ordinal);
            foreach (string rel in candidates)
            {
                if (!IsUnityVisible(rel)) continue;
                if (rel.EndsWith(".meta", StringComparison.Ordinal)) { metas.Add(rel); continue; }
                assetsIsFolder[rel] = false;
                int slash = rel.IndexOf('/');
                while (slash >= 0)
                {
                    string folder = rel.Substring(0, slash);
                    if (IsUnityVisible(folder)) assetsIsFolder[folder] = true;
                    slash = rel.IndexOf('/', slash + 1);
                }
            }
        }
    }
}
