using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Text.Json;

namespace EgoMDM.Package.Tests
{
    /// <summary>One Unity package as mirrored in shared/unity-packages: its folder name, sources and manifest.</summary>
    public sealed class MirroredPackage
    {
        public string Name, Version, Folder;
        /// <summary>Its package.json, or null where the mirror has none (Mathematics is a repository snapshot).</summary>
        public JsonElement? Manifest;
    }

    /// <summary>
    /// The shared Unity package sources, unpacked by Tools~/unpack_unity_packages.sh into .cache/unity-packages
    /// (run here if CI or Tools~/test.sh has not yet: the archives are the source of truth).
    /// </summary>
    public static class UnityPackageMirror
    {
        static readonly object Gate = new object();
        static Dictionary<string, MirroredPackage> _packages;

        public static string ArchiveFolder => Path.Combine(PackageRoot.Shared, "unity-packages");
        public static string Folder => Path.Combine(PackageRoot.Path, ".cache", "unity-packages");

        /// <summary>Mirrored packages by name (one version each).</summary>
        public static Dictionary<string, MirroredPackage> Packages
        {
            get
            {
                lock (Gate)
                {
                    if (_packages != null) return _packages;
                    EnsureUnpacked();
                    var all = new Dictionary<string, MirroredPackage>(StringComparer.Ordinal);
                    foreach (string dir in Directory.GetDirectories(Folder))
                    {
                        string folderName = Path.GetFileName(dir);
                        int at = folderName.IndexOf('@');
                        if (at <= 0) continue;
                        var p = new MirroredPackage
                        {
                            Name = folderName.Substring(0, at), Version = folderName.Substring(at + 1), Folder = dir,
                        };
                        string manifest = Path.Combine(dir, "package.json");
                        if (File.Exists(manifest))
                            using (var doc = JsonDocument.Parse(File.ReadAllText(manifest)))
                                p.Manifest = doc.RootElement.Clone();
                        if (all.ContainsKey(p.Name))
                            throw new InvalidOperationException("two mirrored versions of " + p.Name + " in " + Folder);
                        all[p.Name] = p;
                    }
                    return _packages = all;
                }
            }
        }

        static void EnsureUnpacked()
        {
            if (!Directory.Exists(ArchiveFolder))
                throw new DirectoryNotFoundException("shared/unity-packages not found at " + ArchiveFolder +
                                                     " (shared/ must sit beside the package root, or set EGOMDM_SHARED)");
            bool complete = Directory.Exists(Folder);
            foreach (string archive in Directory.GetFiles(ArchiveFolder, "*.tar.xz"))
            {
                string stamp = Path.Combine(Folder, Path.GetFileName(archive).Replace(".tar.xz", ""), ".unpacked");
                if (!File.Exists(stamp) || File.GetLastWriteTimeUtc(stamp) < File.GetLastWriteTimeUtc(archive)) complete = false;
            }
            if (complete) return;
            var psi = new ProcessStartInfo("bash")
            {
                RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false,
            };
            psi.ArgumentList.Add(Path.Combine(PackageRoot.Path, "Tools~", "unpack_unity_packages.sh"));
            psi.ArgumentList.Add(PackageRoot.Shared);
            using (var proc = Process.Start(psi))
            {
                string output = proc.StandardOutput.ReadToEnd() + proc.StandardError.ReadToEnd();
                proc.WaitForExit();
                if (proc.ExitCode != 0) throw new InvalidOperationException("Tools~/unpack_unity_packages.sh failed:\n" + output);
            }
        }
    }
}
