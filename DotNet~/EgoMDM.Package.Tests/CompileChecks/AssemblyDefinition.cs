using System;
using System.Collections.Generic;
using System.IO;
using System.Text.Json;

namespace EgoMDM.Package.Tests
{
    /// <summary>An .asmdef as Unity reads it: which folder it compiles, with what references, defines and flags.</summary>
    public sealed class AssemblyDefinition
    {
        public readonly struct VersionDefine
        {
            public readonly string Resource, Expression, Define;
            public VersionDefine(string resource, string expression, string define) { Resource = resource; Expression = expression; Define = define; }
        }

        public string Name, Path, Folder, Guid;
        public List<string> References = new List<string>();
        public List<string> IncludePlatforms = new List<string>();
        public List<string> ExcludePlatforms = new List<string>();
        public List<string> DefineConstraints = new List<string>();
        public List<string> PrecompiledReferences = new List<string>();
        public List<VersionDefine> VersionDefines = new List<VersionDefine>();
        public bool AllowUnsafeCode, OverrideReferences, NoEngineReferences, AutoReferenced = true;

        /// <summary>Only the editor compiles it (includePlatforms is exactly Editor).</summary>
        public bool IsEditorOnly => IncludePlatforms.Count == 1 && IncludePlatforms[0] == "Editor";

        public static AssemblyDefinition Load(string path, string root)
        {
            using (var doc = JsonDocument.Parse(File.ReadAllText(path), new JsonDocumentOptions { AllowTrailingCommas = true, CommentHandling = JsonCommentHandling.Skip }))
            {
                var e = doc.RootElement;
                var a = new AssemblyDefinition
                {
                    Name = e.GetProperty("name").GetString(),
                    Path = path,
                    Folder = System.IO.Path.GetRelativePath(root, System.IO.Path.GetDirectoryName(path)).Replace('\\', '/'),
                };
                a.References = Strings(e, "references");
                a.IncludePlatforms = Strings(e, "includePlatforms");
                a.ExcludePlatforms = Strings(e, "excludePlatforms");
                a.DefineConstraints = Strings(e, "defineConstraints");
                a.PrecompiledReferences = Strings(e, "precompiledReferences");
                a.AllowUnsafeCode = Flag(e, "allowUnsafeCode", false);
                a.OverrideReferences = Flag(e, "overrideReferences", false);
                a.NoEngineReferences = Flag(e, "noEngineReferences", false);
                a.AutoReferenced = Flag(e, "autoReferenced", true);
                if (e.TryGetProperty("versionDefines", out var vds) && vds.ValueKind == JsonValueKind.Array)
                    foreach (var vd in vds.EnumerateArray())
                        a.VersionDefines.Add(new VersionDefine(vd.GetProperty("name").GetString(),
                            vd.TryGetProperty("expression", out var x) ? x.GetString() : "", vd.GetProperty("define").GetString()));
                string meta = path + ".meta";
                if (File.Exists(meta))
                    foreach (string line in File.ReadAllLines(meta))
                        if (line.StartsWith("guid:", StringComparison.Ordinal)) a.Guid = line.Substring(5).Trim();
                return a;
            }
        }

        static List<string> Strings(JsonElement e, string property)
        {
            var list = new List<string>();
            if (e.TryGetProperty(property, out var array) && array.ValueKind == JsonValueKind.Array)
                foreach (var s in array.EnumerateArray()) list.Add(s.GetString());
            return list;
        }

        static bool Flag(JsonElement e, string property, bool fallback) =>
            e.TryGetProperty(property, out var v) ? v.ValueKind == JsonValueKind.True : fallback;

        /// <summary>
        /// Every asmdef Unity compiles from this package, Samples~ included (imported samples compile in the user's
        /// project): hidden folders and the other '~' folders (DotNet~, Training~, Tools~ ...) are not Unity's.
        /// </summary>
        public static List<AssemblyDefinition> InPackage(string root)
        {
            var list = new List<AssemblyDefinition>();
            foreach (string f in Directory.GetFiles(root, "*.asmdef", SearchOption.AllDirectories))
            {
                string rel = System.IO.Path.GetRelativePath(root, f).Replace('\\', '/');
                string[] parts = rel.Split('/');
                bool skip = false;
                for (int i = 0; i < parts.Length - 1; i++)
                {
                    string p = parts[i];
                    if (p.StartsWith(".", StringComparison.Ordinal)) skip = true;
                    else if (p.EndsWith("~", StringComparison.Ordinal) && !(i == 0 && p == "Samples~")) skip = true;
                }
                if (!skip) list.Add(Load(f, root));
            }
            list.Sort((x, y) => string.CompareOrdinal(x.Folder, y.Folder));
            return list;
        }
    }
}
