using System;
using System.Collections.Generic;
using System.Text.Json;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Checks the package's pins (package.json and the host project's Packages/manifest.json) against what the
    /// pinned packages themselves require, read from their package.json in shared/unity-packages, transitively.
    /// UPM takes a project's direct pin over a dependency's wish, so a pin below a requirement installs a version
    /// the requiring package was never built against (Burst 1.8.13 under Collections 2.6.4, which wants 1.8.25).
    /// </summary>
    public static class DependencyCheck
    {
        /// <summary>A mirrored package whose version is not the pinned one, and why that is accepted.</summary>
        public static readonly Dictionary<string, string> AcceptedMirrorVersions = new Dictionary<string, string>
        {
            ["com.unity.burst"] = "the mirror holds 1.6.0-pre.2 (attributes and documentation, the newest mirrored); " +
                                  "1.8.x is pinned because Sentis and Collections require it",
            ["com.unity.mathematics"] = "the mirror is a repository snapshot of the 1.3.x line without a package.json",
        };

        /// <summary>Dependencies of dependencies that shared/ does not mirror: UPM fetches them, their own
        /// requirements go unchecked. A new one fails the check until it is listed here with its reason.</summary>
        public static readonly Dictionary<string, string> AcceptedUnmirrored = new Dictionary<string, string>
        {
            ["com.unity.nuget.mono-cecil"] = "Collections' IL post-processing (editor only)",
            ["com.unity.test-framework.performance"] = "Collections' performance tests",
            ["com.unity.xr.management"] = "OpenXR's loader management",
            ["com.unity.xr.legacyinputhelpers"] = "OpenXR's legacy input helpers",
            ["com.unity.ext.nunit"] = "the Test Framework's NUnit 3.5 (DotNet~ uses the NUnit package instead)",
        };

        public static bool IsBuiltIn(string name) => name.StartsWith("com.unity.modules.", StringComparison.Ordinal);

        public sealed class Result
        {
            public readonly List<string> Problems = new List<string>();
            /// <summary>Every requirement met, as "requirer -> name@version": what the check looked at.</summary>
            public readonly List<string> Checked = new List<string>();
            public readonly HashSet<string> UnmirroredSeen = new HashSet<string>();
            /// <summary>What UPM would install: name -> version.</summary>
            public Dictionary<string, string> Installed;
        }

        public static Dictionary<string, string> Dependencies(JsonElement manifest)
        {
            var d = new Dictionary<string, string>(StringComparer.Ordinal);
            if (manifest.TryGetProperty("dependencies", out var deps))
                foreach (var p in deps.EnumerateObject()) d[p.Name] = p.Value.GetString();
            return d;
        }

        /// <summary>A package manifest's Unity floor: "unity" plus "unityRelease" (e.g. 2022.3 + 11f1).</summary>
        public static PackageVersion? UnityFloor(JsonElement manifest)
        {
            if (!manifest.TryGetProperty("unity", out var u)) return null;
            string text = u.GetString();
            if (manifest.TryGetProperty("unityRelease", out var r) && !string.IsNullOrEmpty(r.GetString()))
                text += "." + r.GetString();
            return PackageVersion.Parse(text);
        }

        /// <param name="pins">source ("package.json", "Packages/manifest.json") -> name -> pinned version</param>
        /// <param name="unity">the Unity version the package declares (its "unity" field)</param>
        public static Result Check(Dictionary<string, Dictionary<string, string>> pins, PackageVersion unity,
            IReadOnlyDictionary<string, MirroredPackage> mirror, string self)
        {
            var result = new Result();
            // What gets installed: every pin, then whatever the installed packages require and nobody pinned.
            var installed = new Dictionary<string, string>(StringComparer.Ordinal);
            var pinnedBy = new Dictionary<string, string>(StringComparer.Ordinal);
            var queue = new Queue<string>();
            foreach (var source in pins)
                foreach (var pin in source.Value)
                {
                    if (pin.Key == self) continue;
                    if (pin.Value.StartsWith("file:", StringComparison.Ordinal)) continue;
                    if (!PackageVersion.TryParse(pin.Value, out _))
                    {
                        result.Problems.Add(source.Key + ": " + pin.Key + " pins '" + pin.Value + "', not a version");
                        continue;
                    }
                    if (installed.TryGetValue(pin.Key, out string other) && other != pin.Value)
                        result.Problems.Add(pin.Key + " is pinned to " + other + " in " + pinnedBy[pin.Key] + " but to " +
                                            pin.Value + " in " + source.Key);
                    if (!installed.ContainsKey(pin.Key)) { installed[pin.Key] = pin.Value; pinnedBy[pin.Key] = source.Key; queue.Enqueue(pin.Key); }
                }

            result.Installed = installed;
            var visited = new HashSet<string>(StringComparer.Ordinal);
            while (queue.Count > 0)
            {
                string name = queue.Dequeue();
                if (!visited.Add(name) || IsBuiltIn(name)) continue;
                bool direct = pinnedBy.ContainsKey(name);
                if (!mirror.TryGetValue(name, out MirroredPackage m))
                {
                    if (direct)
                        result.Problems.Add(name + " (pinned in " + pinnedBy[name] + ") has no sources in shared/unity-packages");
                    else if (!AcceptedUnmirrored.ContainsKey(name))
                        result.Problems.Add(name + "@" + installed[name] + " is required but has no sources in shared/unity-packages " +
                                            "(list it in DependencyCheck.AcceptedUnmirrored with its reason if that is acceptable)");
                    else result.UnmirroredSeen.Add(name);
                    continue;
                }
                if (m.Version != installed[name])
                {
                    if (!AcceptedMirrorVersions.ContainsKey(name))
                        result.Problems.Add(name + " is installed at " + installed[name] + " but shared/ mirrors " + m.Version +
                                            ": the stubs and checks would read another version's sources");
                    continue; // another version's manifest says nothing about this one's requirements
                }
                if (m.Manifest == null) { result.Problems.Add(name + "@" + m.Version + " has no package.json in its mirror"); continue; }
                var manifest = m.Manifest.Value;
                PackageVersion? floor = UnityFloor(manifest);
                if (floor.HasValue && floor.Value > unity)
                    result.Problems.Add(name + "@" + m.Version + " needs Unity " + floor.Value + " but the package declares " + unity);
                foreach (var dep in Dependencies(manifest))
                {
                    var need = PackageVersion.Parse(dep.Value);
                    if (installed.TryGetValue(dep.Key, out string have))
                    {
                        if (!pinnedBy.ContainsKey(dep.Key))
                        {
                            // Unpinned: UPM installs the highest version anything asks for.
                            if (PackageVersion.Parse(have) < need) installed[dep.Key] = dep.Value;
                            result.Checked.Add(name + " -> " + dep.Key + "@" + dep.Value + " (resolved " + installed[dep.Key] + ")");
                        }
                        else if (PackageVersion.Parse(have) < need)
                            result.Problems.Add(name + "@" + m.Version + " requires " + dep.Key + " " + dep.Value + " but " +
                                                (pinnedBy.TryGetValue(dep.Key, out string by) ? by + " pins " : "the resolution installs ") + have);
                        else result.Checked.Add(name + " -> " + dep.Key + "@" + dep.Value + " (have " + have + ")");
                    }
                    else
                    {
                        installed[dep.Key] = dep.Value;
                        queue.Enqueue(dep.Key);
                        result.Checked.Add(name + " -> " + dep.Key + "@" + dep.Value + " (resolved)");
                    }
                }
            }
            return result;
        }
    }
}
