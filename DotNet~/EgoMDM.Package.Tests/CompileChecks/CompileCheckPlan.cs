using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// The compile-check projects the package's asmdefs call for: one per asmdef and configuration, compiling
    /// exactly that asmdef's folder (minus nested asmdef folders and the folders Unity skips) with that asmdef's
    /// references (Unity assemblies as the stub projects of those names, package asmdefs as their check projects),
    /// flags and the defines Unity sets for it. An asmdef whose versionDefines name a package that is not installed
    /// gets a second configuration with that package installed (and what it excludes removed), so both sides of
    /// the #if compile. The projects are generated text: CompileCheckProjectTests fails when the files on disk
    /// differ, and EGOMDM_WRITE_CHECKS=1 writes them.
    /// </summary>
    public sealed class CompileCheckPlan
    {
        public sealed class Check
        {
            public AssemblyDefinition Asmdef;
            /// <summary>Project name: the asmdef name, then "." + the versionDefine for a variant configuration.</summary>
            public string Name;
            public string Variant; // null: the default configuration
            public Dictionary<string, string> Installed;
            public List<string> Defines = new List<string>();
            public List<string> ProjectReferences = new List<string>(); // relative to DotNet~
            public bool NUnit;
            public List<string> Excludes = new List<string>(); // package-relative folders
            public string RelativePath => CheckFolder + "/" + Name + "/" + Name + ".csproj";
        }

        public const string CheckFolder = "EgoMDM.Unity.CompileCheck";

        /// <summary>asmdefs already built by a hand-written project, with that project (relative to DotNet~).</summary>
        public static readonly Dictionary<string, string> BuiltElsewhere = new Dictionary<string, string>
        {
            ["EgoMDM.Core"] = "EgoMDM.Core/EgoMDM.Core.csproj",
        };

        public readonly List<Check> Checks = new List<Check>();
        public readonly List<string> Errors = new List<string>();

        /// <summary>The Unity version the package declares, as the defines UNITY_X_Y_OR_NEWER Unity sets for it.</summary>
        public static IEnumerable<string> UnityVersionDefines(PackageVersion unity)
        {
            var known = new[] { (2019, 4), (2020, 3), (2021, 3), (2022, 3), (2023, 1), (6000, 0), (6000, 1), (6000, 2), (6000, 3) };
            yield return "UNITY_5_3_OR_NEWER";
            foreach (var (major, minor) in known)
                if (unity >= PackageVersion.Parse(major + "." + minor)) yield return "UNITY_" + major + "_" + minor + "_OR_NEWER";
        }

        /// <summary>The variant that compiles a player assembly as the editor does (UNITY_EDITOR, UnityEditor
        /// referenced), made where its sources hold #if UNITY_EDITOR blocks: the player check skips them.</summary>
        public const string EditorVariant = "UNITY_EDITOR";

        /// <summary>Whether any source of the asmdef's folder (nested asmdef folders excluded) tests UNITY_EDITOR.</summary>
        public static bool UsesEditorDefine(string root, AssemblyDefinition a, List<AssemblyDefinition> all)
        {
            string dir = Path.Combine(root, a.Folder);
            if (!Directory.Exists(dir)) return false;
            var nested = all.Where(o => o != a && o.Folder.StartsWith(a.Folder + "/", StringComparison.Ordinal))
                .Select(o => Path.Combine(root, o.Folder) + Path.DirectorySeparatorChar).ToList();
            foreach (string f in Directory.GetFiles(dir, "*.cs", SearchOption.AllDirectories))
                if (!nested.Any(n => f.StartsWith(n, StringComparison.Ordinal)) && File.ReadAllText(f).Contains("UNITY_EDITOR"))
                    return true;
            return false;
        }

        public static CompileCheckPlan For(string root, List<AssemblyDefinition> asmdefs, PackageVersion unity,
            Dictionary<string, string> installed, IReadOnlyDictionary<string, MirroredPackage> mirror,
            Func<AssemblyDefinition, bool> usesEditorDefine = null)
        {
            usesEditorDefine = usesEditorDefine ?? (a => UsesEditorDefine(root, a, asmdefs));
            var plan = new CompileCheckPlan();
            var byName = asmdefs.ToDictionary(a => a.Name, StringComparer.Ordinal);
            var byGuid = asmdefs.Where(a => a.Guid != null).ToDictionary(a => a.Guid, a => a.Name, StringComparer.Ordinal);
            foreach (var a in asmdefs)
            {
                if (BuiltElsewhere.ContainsKey(a.Name)) continue;
                var configs = new List<(string variant, Dictionary<string, string> installed)> { (null, installed) };
                foreach (var vd in a.VersionDefines)
                {
                    if (vd.Resource == "Unity" || installed.ContainsKey(vd.Resource)) continue;
                    if (!mirror.TryGetValue(vd.Resource, out var m))
                    {
                        plan.Errors.Add(a.Name + ": versionDefine " + vd.Define + " names " + vd.Resource + ", which shared/ does not mirror");
                        continue;
                    }
                    var with = new Dictionary<string, string>(installed, StringComparer.Ordinal) { [vd.Resource] = m.Version };
                    if (UnityAssemblies.Excludes.TryGetValue(vd.Resource, out var gone))
                        foreach (string g in gone) with.Remove(g);
                    configs.Add((vd.Define, with));
                }
                if (!a.IsEditorOnly && usesEditorDefine(a)) configs.Add((EditorVariant, installed));
                foreach (var (variant, inst) in configs)
                    plan.Checks.Add(plan.Build(a, variant, inst, unity, asmdefs, byName, byGuid));
            }
            return plan;
        }

        Check Build(AssemblyDefinition a, string variant, Dictionary<string, string> installed, PackageVersion unity,
            List<AssemblyDefinition> all, Dictionary<string, AssemblyDefinition> byName, Dictionary<string, string> byGuid)
        {
            var c = new Check { Asmdef = a, Variant = variant, Installed = installed, Name = variant == null ? a.Name : a.Name + "." + variant };
            var refs = new List<string>();
            foreach (string raw in a.References)
            {
                string r = raw;
                if (r.StartsWith("GUID:", StringComparison.Ordinal) && !byGuid.TryGetValue(r.Substring(5), out r))
                {
                    Errors.Add(a.Name + ": reference " + raw + " is no asmdef of this package");
                    continue;
                }
                if (byName.ContainsKey(r))
                {
                    // A variant (a package installed that switches a backend) sees the same variant of the package's
                    // own assemblies that define it, as one Unity project compiles them all with that package.
                    string target = variant != null && variant != EditorVariant && byName[r].VersionDefines.Any(v => v.Define == variant)
                        ? r + "." + variant
                        : r;
                    refs.Add(BuiltElsewhere.TryGetValue(r, out string p) ? p : CheckFolder + "/" + target + "/" + target + ".csproj");
                }
                else if (UnityAssemblies.Package.TryGetValue(r, out string package))
                {
                    // Unity skips a reference to an assembly that is not installed (a warning, not an error).
                    if (package == null || installed.ContainsKey(package)) refs.Add(UnityAssemblies.StubProject(r));
                }
                else Errors.Add(a.Name + ": reference " + r + " is neither an asmdef of this package nor a stubbed Unity assembly (UnityAssemblies)");
            }
            bool editor = a.IsEditorOnly || variant == EditorVariant;
            if (!a.NoEngineReferences) refs.Add(UnityAssemblies.StubProject("UnityEngine"));
            // Player builds have no UnityEditor: only editor-only assemblies, and the editor variant, see it.
            if (editor && !a.NoEngineReferences) refs.Add(UnityAssemblies.StubProject("UnityEditor"));
            c.ProjectReferences = refs.Distinct().ToList();

            bool tests = a.References.Contains("UnityEngine.TestRunner") || a.References.Contains("UnityEditor.TestRunner") ||
                         a.PrecompiledReferences.Contains("nunit.framework.dll");
            foreach (string p in a.PrecompiledReferences)
            {
                if (!a.OverrideReferences) continue; // without overrideReferences Unity ignores the list
                if (p == "nunit.framework.dll") c.NUnit = true;
                else Errors.Add(a.Name + ": precompiled reference " + p + " has no stand-in");
            }

            var defines = new List<string>(UnityVersionDefines(unity));
            if (editor) defines.Add("UNITY_EDITOR");
            if (tests) defines.Add("UNITY_INCLUDE_TESTS");
            if (installed.ContainsKey("com.unity.inputsystem")) defines.Add("ENABLE_INPUT_SYSTEM");
            // Unity defines ENABLE_VR on the platforms that have the XR module (desktop, Android, the editor): the
            // ones a VR package builds for. Without it the Input System's XR devices, and the code using them, vanish.
            if (installed.ContainsKey("com.unity.modules.xr")) defines.Add("ENABLE_VR");
            foreach (var vd in a.VersionDefines)
            {
                bool on = vd.Resource == "Unity"
                    ? PackageVersion.Satisfies(vd.Expression, unity)
                    : installed.TryGetValue(vd.Resource, out string v) && PackageVersion.TryParse(v, out var pv) && PackageVersion.Satisfies(vd.Expression, pv);
                if (on) defines.Add(vd.Define);
            }
            c.Defines = defines.Distinct().OrderBy(d => d, StringComparer.Ordinal).ToList();
            foreach (string constraint in a.DefineConstraints)
                if (!ConstraintHolds(constraint, c.Defines))
                    Errors.Add(c.Name + ": defineConstraint " + constraint + " does not hold with " + string.Join(";", c.Defines) +
                               ": Unity would not compile this assembly");

            foreach (var other in all)
                if (other != a && other.Folder.StartsWith(a.Folder + "/", StringComparison.Ordinal))
                    c.Excludes.Add(other.Folder);
            c.Excludes.Sort(StringComparer.Ordinal);
            return c;
        }

        /// <summary>A defineConstraints entry: symbols joined by ||, each possibly negated with !.</summary>
        public static bool ConstraintHolds(string constraint, ICollection<string> defines)
        {
            foreach (string alt in constraint.Split(new[] { "||" }, StringSplitOptions.None))
            {
                string s = alt.Trim();
                bool negate = s.StartsWith("!", StringComparison.Ordinal);
                if (negate) s = s.Substring(1).Trim();
                if (defines.Contains(s) != negate) return true;
            }
            return false;
        }

        public static string ProjectText(Check c)
        {
            string up = "../../"; // from DotNet~/EgoMDM.Unity.CompileCheck/<Name>/ to DotNet~/
            var sb = new StringBuilder();
            sb.Append("<Project Sdk=\"Microsoft.NET.Sdk\">\n");
            sb.Append("  <!-- Generated from " + c.Asmdef.Folder + "/" + System.IO.Path.GetFileName(c.Asmdef.Path) +
                      (c.Variant == null ? "" : " with " + c.Variant + " (" + string.Join(", ", c.Asmdef.VersionDefines.Where(v => v.Define == c.Variant).Select(v => v.Resource)) + " installed)") +
                      " by EgoMDM.Package.Tests/CompileChecks:\n");
            sb.Append("       do not edit; to regenerate, run CompileCheckProjectTests with EGOMDM_WRITE_CHECKS=1. -->\n");
            sb.Append("  <PropertyGroup>\n");
            sb.Append("    <AssemblyName>" + c.Asmdef.Name + "</AssemblyName>\n");
            sb.Append("    <CheckFolder>" + c.Asmdef.Folder + "</CheckFolder>\n");
            sb.Append("    <CheckExclude>" + string.Join(";", c.Excludes.Select(e => "$(PackageRoot)" + e + "/**")) + "</CheckExclude>\n");
            sb.Append("    <AllowUnsafeBlocks>" + (c.Asmdef.AllowUnsafeCode ? "true" : "false") + "</AllowUnsafeBlocks>\n");
            sb.Append("    <CheckDefines>" + string.Join(";", c.Defines) + "</CheckDefines>\n");
            sb.Append("  </PropertyGroup>\n");
            sb.Append("  <Import Project=\"../CompileCheck.targets\" />\n");
            sb.Append("  <ItemGroup>\n");
            foreach (string r in c.ProjectReferences)
                sb.Append("    <ProjectReference Include=\"" + up + r + "\" />\n");
            if (c.NUnit)
                sb.Append("    <!-- nunit.framework.dll: Unity's is NUnit 3.5, whose API 3.14 extends; the tests keep to 3.5. -->\n" +
                          "    <PackageReference Include=\"NUnit\" Version=\"3.14.0\" />\n");
            sb.Append("  </ItemGroup>\n");
            sb.Append("</Project>\n");
            return sb.ToString();
        }

        /// <summary>The solution: every project under DotNet~ (hand-written, stubs, checks), sorted.</summary>
        public static string SolutionText(IEnumerable<string> projects)
        {
            var sb = new StringBuilder("<Solution>\n");
            foreach (string p in projects.OrderBy(p => p, StringComparer.Ordinal))
                sb.Append("  <Project Path=\"" + p + "\" />\n");
            return sb.Append("</Solution>\n").ToString();
        }
    }
}
