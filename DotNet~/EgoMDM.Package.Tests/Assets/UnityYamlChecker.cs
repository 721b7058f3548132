using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using Microsoft.CodeAnalysis;
using Microsoft.CodeAnalysis.CSharp;
using Microsoft.CodeAnalysis.CSharp.Syntax;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Checks prefabs, scenes and assets written as Unity YAML text, the three ways such a file breaks silently in
    /// the editor: a MonoBehaviour whose <c>m_Script</c> GUID no script declares (a "missing script"), a serialized
    /// field name the component does not have (its value is dropped on load), and a <c>{fileID: N}</c> that names
    /// no document of the file (a null reference where one was meant). External references must name a GUID a
    /// .meta of the package declares, or one of Unity's built-in resource GUIDs.
    /// </summary>
    public sealed class UnityYamlChecker
    {
        public sealed class Script
        {
            public string Guid, Path, ClassName;
            public HashSet<string> Fields = new HashSet<string>(StringComparer.Ordinal);
        }

        /// <summary>Unity's built-in resource files, referenced by GUID from any project.</summary>
        public static readonly Dictionary<string, string> BuiltInGuids = new Dictionary<string, string>
        {
            ["0000000000000000e000000000000000"] = "Library/unity default resources... (built-in extra resources)",
            ["0000000000000000f000000000000000"] = "Resources/unity_builtin_extra (default resources)",
            ["0000000000000000d000000000000000"] = "built-in editor resources",
        };

        /// <summary>Scripts of other packages a YAML asset may use (the mirrored sources carry no .meta, so their
        /// GUIDs are listed here, each with its type and package); their fields are not checked.</summary>
        public static readonly Dictionary<string, string> KnownExternalScripts = new Dictionary<string, string>();

        /// <summary>Fields every MonoBehaviour document carries, whatever its script.</summary>
        static readonly HashSet<string> MonoBehaviourFields = new HashSet<string>(StringComparer.Ordinal)
        {
            "m_ObjectHideFlags", "m_CorrespondingSourceObject", "m_PrefabInstance", "m_PrefabAsset", "m_GameObject",
            "m_Enabled", "m_EditorHideFlags", "m_Script", "m_Name", "m_EditorClassIdentifier", "serializedVersion",
        };

        /// <summary>Types a serializable class may derive from without adding fields of its own here.</summary>
        static readonly HashSet<string> EngineBases = new HashSet<string>(StringComparer.Ordinal)
            { "MonoBehaviour", "ScriptableObject", "Behaviour", "Component", "Object", "StateMachineBehaviour" };

        public readonly Dictionary<string, Script> Scripts = new Dictionary<string, Script>(StringComparer.Ordinal);
        public readonly HashSet<string> PackageGuids = new HashSet<string>(StringComparer.Ordinal);
        readonly Dictionary<string, ClassDeclarationSyntax> _classes = new Dictionary<string, ClassDeclarationSyntax>(StringComparer.Ordinal);

        /// <param name="sources">every C# source: (path, text, guid of its .meta or null)</param>
        /// <param name="otherGuids">GUIDs of the package's other .meta files (textures, materials, prefabs ...)</param>
        public UnityYamlChecker(IEnumerable<(string path, string text, string guid)> sources, IEnumerable<string> otherGuids)
        {
            foreach (string g in otherGuids) PackageGuids.Add(g);
            var parsed = new List<(string path, CompilationUnitSyntax root, string guid)>();
            foreach (var (path, text, guid) in sources)
            {
                var root = (CompilationUnitSyntax)CSharpSyntaxTree.ParseText(text, new CSharpParseOptions(LanguageVersion.CSharp9)).GetRoot();
                parsed.Add((path, root, guid));
                foreach (var c in root.DescendantNodes().OfType<ClassDeclarationSyntax>())
                    if (!_classes.ContainsKey(c.Identifier.ValueText)) _classes[c.Identifier.ValueText] = c;
                if (guid != null) PackageGuids.Add(guid);
            }
            foreach (var (path, _, guid) in parsed)
            {
                if (guid == null) continue;
                // Unity binds a MonoScript to the class named like its file.
                string name = System.IO.Path.GetFileNameWithoutExtension(path);
                var script = new Script { Guid = guid, Path = path, ClassName = name };
                if (_classes.TryGetValue(name, out var cls)) CollectFields(cls, script.Fields, 0);
                else script.ClassName = null;
                Scripts[guid] = script;
            }
        }

        static bool HasAttribute(SyntaxList<AttributeListSyntax> lists, string name, string target = null) =>
            lists.Any(l => (target == null ? l.Target == null : l.Target?.Identifier.ValueText == target) &&
                           l.Attributes.Any(a => { string n = a.Name.ToString(); n = n.Substring(n.LastIndexOf('.') + 1); return n == name || n == name + "Attribute"; }));

        /// <summary>Unity's serialization rules for a field: an instance field, neither const nor readonly, that is
        /// public or [SerializeField]/[SerializeReference], and not [NonSerialized]; an auto-property with
        /// [field: SerializeField] serializes its backing field. Base classes of the package count too.</summary>
        void CollectFields(ClassDeclarationSyntax cls, HashSet<string> fields, int depth)
        {
            foreach (var member in cls.Members)
            {
                if (member is FieldDeclarationSyntax f)
                {
                    var mods = f.Modifiers;
                    if (mods.Any(SyntaxKind.StaticKeyword) || mods.Any(SyntaxKind.ConstKeyword) || mods.Any(SyntaxKind.ReadOnlyKeyword)) continue;
                    if (HasAttribute(f.AttributeLists, "NonSerialized")) continue;
                    bool serialized = mods.Any(SyntaxKind.PublicKeyword) || HasAttribute(f.AttributeLists, "SerializeField") ||
                                      HasAttribute(f.AttributeLists, "SerializeReference");
                    if (!serialized) continue;
                    foreach (var v in f.Declaration.Variables) fields.Add(v.Identifier.ValueText);
                }
                else if (member is PropertyDeclarationSyntax p && HasAttribute(p.AttributeLists, "SerializeField", "field"))
                    fields.Add("<" + p.Identifier.ValueText + ">k__BackingField");
            }
            if (depth > 16 || cls.BaseList == null) return;
            foreach (var b in cls.BaseList.Types)
            {
                string name = b.Type is GenericNameSyntax g ? g.Identifier.ValueText : b.Type.ToString().Split('.').Last();
                if (EngineBases.Contains(name)) continue;
                if (_classes.TryGetValue(name, out var baseClass)) CollectFields(baseClass, fields, depth + 1);
            }
        }

        static readonly Regex DocumentHeader = new Regex(@"^--- !u!(\d+) &(-?\d+)( stripped)?\s*$");
        static readonly Regex Reference = new Regex(@"\{fileID: (-?\d+)(?:, guid: ([0-9A-Za-z]+), type: (\d+))?\}");
        static readonly Regex TopLevelKey = new Regex(@"^  ([A-Za-z_<>][A-Za-z0-9_<>.]*):");
        static readonly Regex ScriptLine = new Regex(@"^  m_Script: \{fileID: (-?\d+)(?:, guid: ([0-9A-Za-z]+), type: (\d+))?\}");

        sealed class Document
        {
            public int ClassId, Line;
            public string Anchor, TypeName;
            public List<(string text, int line)> Lines = new List<(string, int)>();
        }

        public List<string> Check(string name, string text)
        {
            var problems = new List<string>();
            string[] lines = text.Replace("\r\n", "\n").Split('\n');
            if (lines.Length == 0 || !lines[0].StartsWith("%YAML", StringComparison.Ordinal))
                problems.Add(name + ": not Unity YAML (no %YAML header; binary serialization cannot be checked or merged)");
            var docs = new List<Document>();
            Document current = null;
            for (int i = 0; i < lines.Length; i++)
            {
                var m = DocumentHeader.Match(lines[i]);
                if (m.Success)
                {
                    current = new Document { ClassId = int.Parse(m.Groups[1].Value), Anchor = m.Groups[2].Value, Line = i + 1 };
                    docs.Add(current);
                    continue;
                }
                if (lines[i].StartsWith("--- ", StringComparison.Ordinal))
                    problems.Add(name + ":" + (i + 1) + ": malformed document header '" + lines[i] + "'");
                if (current == null) continue;
                if (current.TypeName == null && lines[i].EndsWith(":", StringComparison.Ordinal) && !lines[i].StartsWith(" ", StringComparison.Ordinal))
                    current.TypeName = lines[i].TrimEnd(':');
                else current.Lines.Add((lines[i], i + 1));
            }
            if (docs.Count == 0) problems.Add(name + ": no documents");

            var anchors = new HashSet<string>(StringComparer.Ordinal);
            foreach (var d in docs)
                if (!anchors.Add(d.Anchor)) problems.Add(name + ":" + d.Line + ": two documents share the fileID &" + d.Anchor);

            foreach (var d in docs)
                foreach (var (line, number) in d.Lines)
                {
                    if (d.ClassId == 114 && ScriptLine.IsMatch(line)) continue; // the script check below reports it
                    foreach (Match r in Reference.Matches(line))
                    {
                        string id = r.Groups[1].Value, guid = r.Groups[2].Success ? r.Groups[2].Value : null;
                        if (guid == null)
                        {
                            if (id != "0" && !anchors.Contains(id))
                                problems.Add(name + ":" + number + ": {fileID: " + id + "} names no document of this file");
                        }
                        else if (!PackageGuids.Contains(guid) && !BuiltInGuids.ContainsKey(guid) && !KnownExternalScripts.ContainsKey(guid))
                            problems.Add(name + ":" + number + ": guid " + guid + " is declared by no .meta of the package and is no built-in resource");
                    }
                }

            foreach (var d in docs.Where(x => x.ClassId == 114 && x.TypeName == "MonoBehaviour"))
            {
                string guid = null;
                foreach (var (line, _) in d.Lines)
                {
                    var s = ScriptLine.Match(line);
                    if (s.Success) guid = s.Groups[2].Success ? s.Groups[2].Value : "";
                }
                if (guid == null) { problems.Add(name + ":" + d.Line + ": MonoBehaviour &" + d.Anchor + " has no m_Script"); continue; }
                if (guid.Length == 0) continue; // {fileID: 0}: a stripped or placeholder component
                if (KnownExternalScripts.ContainsKey(guid)) continue;
                if (!Scripts.TryGetValue(guid, out var script))
                {
                    problems.Add(name + ":" + d.Line + ": MonoBehaviour &" + d.Anchor + " uses script guid " + guid + ", which no script of the package declares (a missing script)");
                    continue;
                }
                if (script.ClassName == null)
                {
                    problems.Add(name + ":" + d.Line + ": " + script.Path + " declares no class named like the file, so Unity binds no script");
                    continue;
                }
                foreach (var (line, number) in d.Lines)
                {
                    var k = TopLevelKey.Match(line);
                    if (!k.Success) continue;
                    string key = k.Groups[1].Value;
                    if (MonoBehaviourFields.Contains(key)) continue;
                    if (!script.Fields.Contains(key))
                        problems.Add(name + ":" + number + ": " + script.ClassName + " has no serialized field '" + key + "' (its value would be dropped)");
                }
            }
            return problems;
        }

        /// <summary>The checker for the package on disk: every Unity-visible .cs with its .meta GUID, every other .meta.</summary>
        public static UnityYamlChecker ForPackage(string root, IEnumerable<string> files)
        {
            var sources = new List<(string, string, string)>();
            var others = new List<string>();
            foreach (string rel in files)
            {
                if (!rel.EndsWith(".meta", StringComparison.Ordinal) || !UnityAssetListing.IsUnityVisible(rel)) continue;
                string guid = MetaGuid(Path.Combine(root, rel));
                if (guid == null) continue;
                string asset = rel.Substring(0, rel.Length - ".meta".Length);
                if (asset.EndsWith(".cs", StringComparison.Ordinal) && File.Exists(Path.Combine(root, asset)))
                    sources.Add((asset, File.ReadAllText(Path.Combine(root, asset)), guid));
                else others.Add(guid);
            }
            return new UnityYamlChecker(sources, others);
        }

        static string MetaGuid(string path)
        {
            foreach (string line in File.ReadLines(path))
                if (line.StartsWith("guid:", StringComparison.Ordinal)) return line.Substring(5).Trim();
            return null;
        }

        public static bool IsYamlAsset(string rel) =>
            rel.EndsWith(".prefab", StringComparison.Ordinal) || rel.EndsWith(".unity", StringComparison.Ordinal) ||
            rel.EndsWith(".asset", StringComparison.Ordinal);
    }
}
