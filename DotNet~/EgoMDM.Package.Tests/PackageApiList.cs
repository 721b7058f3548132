using System;
using System.Collections.Generic;
using System.IO;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// DotNet~/UnityStubs/package-api.txt: the stubbed API of packages that unity6-api.db lacks, one
    /// <c>fqn | kind | documentation URL</c> a line, each found on the cited Unity documentation page.
    /// </summary>
    public sealed class PackageApiList
    {
        public readonly struct Entry
        {
            public readonly string Fqn, Kind, Url;
            public readonly int Line;

            public Entry(string fqn, string kind, string url, int line) { Fqn = fqn; Kind = kind; Url = url; Line = line; }
        }

        /// <summary>Namespaces whose API is documented only with their packages (not in the database).</summary>
        public static readonly string[] PackageNamespaces =
            {
                "Unity.Mathematics", "Unity.Burst", "Unity.Sentis", "Unity.InferenceEngine", "UnityEngine.XR.OpenXR", "UnityEngine.TestTools",
                // The database records part of the Input System, with its properties as fields: its sources decide.
                "UnityEngine.InputSystem", "Unity.XR.CoreUtils",
            };

        public readonly List<Entry> Entries = new List<Entry>();
        public readonly List<string> Errors = new List<string>();

        public static string DefaultPath => Path.Combine(PackageRoot.Path, "DotNet~", "UnityStubs", "package-api.txt");

        public static bool IsPackageNamespace(string ns)
        {
            if (ns == null) return false;
            foreach (string p in PackageNamespaces)
                if (ns == p || ns.StartsWith(p + ".", StringComparison.Ordinal)) return true;
            return false;
        }

        public static PackageApiList Parse(string[] lines)
        {
            var list = new PackageApiList();
            for (int i = 0; i < lines.Length; i++)
            {
                string line = lines[i].Trim();
                if (line.Length == 0 || line.StartsWith("#", StringComparison.Ordinal)) continue;
                string[] parts = line.Split('|');
                if (parts.Length != 3)
                {
                    list.Errors.Add("line " + (i + 1) + ": expected 'fqn | kind | url'");
                    continue;
                }
                string fqn = parts[0].Trim(), kind = parts[1].Trim(), url = parts[2].Trim();
                if (Array.IndexOf(new[] { "type", "field", "property", "method", "event" }, kind) < 0)
                    list.Errors.Add("line " + (i + 1) + ": unknown kind '" + kind + "'");
                if (!IsUnityDocumentation(url))
                    list.Errors.Add("line " + (i + 1) + ": '" + url + "' is not a Unity documentation page");
                list.Entries.Add(new Entry(fqn, kind, url, i + 1));
            }
            return list;
        }

        static bool IsUnityDocumentation(string url)
        {
            if (!Uri.TryCreate(url, UriKind.Absolute, out Uri uri) || uri.Scheme != "https") return false;
            string host = uri.Host;
            return host == "docs.unity3d.com" || host == "docs.unity.com" || host == "docs.unity.cn";
        }
    }
}
