using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Every asmdef has compile-check projects that equal what its asmdef calls for (CompileCheckPlan), and the
    /// solution builds them all: a check project that drifts from its asmdef, or an asmdef without one, fails here.
    /// Set EGOMDM_WRITE_CHECKS=1 to (re)write the projects and DotNet~/EgoMDM.slnx instead.
    /// </summary>
    public class CompileCheckProjectTests
    {
        static string DotNet => Path.Combine(PackageRoot.Path, "DotNet~");
        static bool Write => Environment.GetEnvironmentVariable("EGOMDM_WRITE_CHECKS") == "1";

        static JsonElement Load(string rel)
        {
            using (var doc = JsonDocument.Parse(File.ReadAllText(Path.Combine(PackageRoot.Path, rel))))
                return doc.RootElement.Clone();
        }

        public static CompileCheckPlan RealPlan()
        {
            var unity = PackageVersion.Parse(Load("package.json").GetProperty("unity").GetString());
            var pins = new Dictionary<string, Dictionary<string, string>>
            {
                ["package.json"] = DependencyCheck.Dependencies(Load("package.json")),
                ["Packages/manifest.json"] = DependencyCheck.Dependencies(Load("Packages/manifest.json")),
            };
            var installed = DependencyCheck.Check(pins, unity, UnityPackageMirror.Packages, "com.egomdm.body").Installed;
            return CompileCheckPlan.For(PackageRoot.Path, AssemblyDefinition.InPackage(PackageRoot.Path), unity, installed,
                UnityPackageMirror.Packages);
        }

        /// <summary>Lines of <paramref name="actual"/> that differ from <paramref name="expected"/>, for the message.</summary>
        public static List<string> Drift(string expected, string actual)
        {
            var e = expected.Replace("\r\n", "\n").Split('\n');
            var a = actual.Replace("\r\n", "\n").Split('\n');
            var d = new List<string>();
            foreach (string l in e.Except(a)) d.Add("  expected: " + l.Trim());
            foreach (string l in a.Except(e)) d.Add("  found:    " + l.Trim());
            return d;
        }

        [Test]
        public void EveryCheckProjectEqualsWhatItsAsmdefCallsFor()
        {
            var plan = RealPlan();
            Assert.That(plan.Errors, Is.Empty, string.Join("\n", plan.Errors));
            var problems = new List<string>();
            foreach (var c in plan.Checks)
            {
                string path = Path.Combine(DotNet, c.RelativePath);
                string expected = CompileCheckPlan.ProjectText(c);
                System.Xml.Linq.XDocument.Parse(expected); // MSBuild must be able to load it
                if (Write)
                {
                    Directory.CreateDirectory(Path.GetDirectoryName(path));
                    File.WriteAllText(path, expected);
                    continue;
                }
                if (!File.Exists(path)) { problems.Add(c.Asmdef.Folder + ": no check project " + c.RelativePath); continue; }
                string actual = File.ReadAllText(path);
                if (actual.Replace("\r\n", "\n") != expected)
                    problems.Add(c.RelativePath + " drifted from " + c.Asmdef.Folder + "'s asmdef:\n" + string.Join("\n", Drift(expected, actual)));
            }
            // A check project without its asmdef (renamed, deleted) would keep passing on stale settings.
            var planned = new HashSet<string>(plan.Checks.Select(c => c.Name));
            foreach (string dir in Directory.GetDirectories(Path.Combine(DotNet, CompileCheckPlan.CheckFolder)))
                if (!planned.Contains(Path.GetFileName(dir)) && Directory.GetFiles(dir, "*.csproj").Length > 0)
                    problems.Add(CompileCheckPlan.CheckFolder + "/" + Path.GetFileName(dir) + " matches no asmdef: delete it");
            Assert.That(problems, Is.Empty, string.Join("\n", problems) +
                "\n(EGOMDM_WRITE_CHECKS=1 dotnet test DotNet~/EgoMDM.Package.Tests --filter CompileCheckProjectTests rewrites them)");
        }

        [Test]
        public void EveryAsmdefIsCompileChecked()
        {
            var plan = RealPlan();
            var asmdefs = AssemblyDefinition.InPackage(PackageRoot.Path);
            Assert.That(asmdefs.Select(a => a.Name), Is.SupersetOf(new[] { "EgoMDM", "EgoMDM.Core", "EgoMDM.Editor", "EgoMDM.Tests.Editor", "EgoMDM.Tests.Runtime" }));
            foreach (var a in asmdefs)
            {
                if (CompileCheckPlan.BuiltElsewhere.TryGetValue(a.Name, out string project))
                {
                    // The hand-written project must compile exactly that folder.
                    string text = File.ReadAllText(Path.Combine(DotNet, project));
                    StringAssert.Contains("<Compile Include=\"$(PackageRoot)" + a.Folder + "/**/*.cs\" />", text, project);
                    Assert.That(asmdefs.Any(o => o != a && o.Folder.StartsWith(a.Folder + "/")), Is.False, a.Folder + " holds a nested asmdef");
                    continue;
                }
                Assert.That(plan.Checks.Any(c => c.Asmdef.Name == a.Name && c.Variant == null), Is.True, a.Name + " has no check");
            }
        }

        [Test]
        public void RuntimeIsCheckedAgainstSentisAndAgainstInferenceEngineWhenItSaysSo()
        {
            var plan = RealPlan();
            var runtime = plan.Checks.Where(c => c.Asmdef.Name == "EgoMDM").ToList();
            var rt = runtime.Single(c => c.Variant == null);
            Assert.That(rt.ProjectReferences, Does.Not.Contain(UnityAssemblies.StubProject("UnityEditor")), "player builds have no UnityEditor");
            Assert.That(rt.Defines, Does.Not.Contain("UNITY_EDITOR"));
            Assert.That(rt.Defines, Does.Contain("UNITY_6000_0_OR_NEWER"));
            Assert.That(rt.Installed.ContainsKey("com.unity.sentis"), Is.True);
            // The device sources compile only on a VR platform with the Input System (ENABLE_VR, ENABLE_INPUT_SYSTEM):
            // without those defines the check would compile none of them and pass.
            Assert.That(rt.Defines, Does.Contain("ENABLE_VR"));
            Assert.That(rt.Defines, Does.Contain("ENABLE_INPUT_SYSTEM"));
            var vd = runtime.Single(c => c.Variant == null).Asmdef.VersionDefines.Where(v => v.Resource == "com.unity.ai.inference").ToList();
            Assert.That(vd.Count, Is.EqualTo(1), "Runtime/EgoMDM.asmdef switches to Inference Engine through one versionDefine");
            var ie = runtime.Single(c => c.Variant == vd[0].Define);
            Assert.That(ie.Defines, Does.Contain(vd[0].Define));
            Assert.That(ie.Installed.ContainsKey("com.unity.sentis"), Is.False);
            Assert.That(ie.ProjectReferences, Does.Not.Contain(UnityAssemblies.StubProject("Unity.Sentis")));
        }

        [Test]
        public void SolutionBuildsEveryProject()
        {
            var projects = Directory.GetFiles(DotNet, "*.csproj", SearchOption.AllDirectories)
                .Select(p => Path.GetRelativePath(DotNet, p).Replace('\\', '/'))
                .Where(p => !p.StartsWith("artifacts/", StringComparison.Ordinal))
                .ToList();
            var plan = RealPlan();
            if (Write)
            {
                projects = projects.Union(plan.Checks.Select(c => c.RelativePath)).ToList();
                File.WriteAllText(Path.Combine(DotNet, "EgoMDM.slnx"), CompileCheckPlan.SolutionText(projects));
            }
            string sln = File.ReadAllText(Path.Combine(DotNet, "EgoMDM.slnx"));
            foreach (string p in projects.Union(plan.Checks.Select(c => c.RelativePath)))
                StringAssert.Contains("<Project Path=\"" + p + "\" />", sln, "DotNet~/EgoMDM.slnx does not build " + p);
            foreach (string stub in UnityAssemblies.Package.Keys)
                Assert.That(File.Exists(Path.Combine(DotNet, UnityAssemblies.StubProject(stub))), Is.True, "no stub project for " + stub);
        }

        // The plan itself, on synthetic asmdefs: each rule must be able to fail.

        static AssemblyDefinition Asm(string name, string folder, params string[] references) =>
            new AssemblyDefinition { Name = name, Folder = folder, Path = folder + "/" + name + ".asmdef", References = references.ToList() };

        static readonly Dictionary<string, string> SentisInstalled = new Dictionary<string, string>
            { ["com.unity.sentis"] = "2.1.3", ["com.unity.burst"] = "1.8.25", ["com.unity.test-framework"] = "1.4.6" };

        static Dictionary<string, MirroredPackage> MirrorWithInference => new Dictionary<string, MirroredPackage>
            { ["com.unity.ai.inference"] = new MirroredPackage { Name = "com.unity.ai.inference", Version = "2.2.1" } };

        [Test]
        public void AVersionDefineOnAnAbsentPackageGetsItsOwnConfiguration()
        {
            var rt = Asm("Rt", "Runtime", "Unity.Sentis", "Unity.InferenceEngine", "Unity.Burst");
            rt.VersionDefines.Add(new AssemblyDefinition.VersionDefine("com.unity.ai.inference", "2.0.0", "USE_IE"));
            rt.VersionDefines.Add(new AssemblyDefinition.VersionDefine("com.unity.burst", "[1.9,2.0)", "NEW_BURST"));
            rt.VersionDefines.Add(new AssemblyDefinition.VersionDefine("Unity", "6000.0", "UNITY_SIX"));
            var plan = CompileCheckPlan.For("/", new List<AssemblyDefinition> { rt }, PackageVersion.Parse("6000.0"), SentisInstalled, MirrorWithInference, a => false);
            Assert.That(plan.Errors, Is.Empty, string.Join("\n", plan.Errors));
            Assert.That(plan.Checks.Select(c => c.Name), Is.EqualTo(new[] { "Rt", "Rt.USE_IE" }));
            var a = plan.Checks[0];
            var b = plan.Checks[1];
            Assert.That(a.ProjectReferences, Is.EqualTo(new[]
                { UnityAssemblies.StubProject("Unity.Sentis"), UnityAssemblies.StubProject("Unity.Burst"), UnityAssemblies.StubProject("UnityEngine") }));
            Assert.That(b.ProjectReferences, Is.EqualTo(new[]
                { UnityAssemblies.StubProject("Unity.InferenceEngine"), UnityAssemblies.StubProject("Unity.Burst"), UnityAssemblies.StubProject("UnityEngine") }));
            Assert.That(a.Defines, Does.Not.Contain("USE_IE"));
            Assert.That(b.Defines, Does.Contain("USE_IE"));
            Assert.That(a.Defines, Does.Not.Contain("NEW_BURST"), "1.8.25 is outside [1.9,2.0)");
            Assert.That(a.Defines, Does.Contain("UNITY_SIX"));
            Assert.That(a.Defines, Does.Not.Contain("UNITY_INCLUDE_TESTS"));
            Assert.That(a.Defines, Does.Not.Contain("ENABLE_INPUT_SYSTEM"));
        }

        [Test]
        public void EditorOnlyAndTestAssembliesGetTheirDefinesAndReferences()
        {
            var rt = Asm("Rt", "Runtime");
            var core = Asm("EgoMDM.Core", "Runtime/Core");
            var ed = Asm("Ed", "Editor", "Rt", "EgoMDM.Core");
            ed.IncludePlatforms.Add("Editor");
            var tests = Asm("T", "Tests/Runtime", "Rt", "UnityEngine.TestRunner", "Unity.InputSystem");
            tests.OverrideReferences = true;
            tests.PrecompiledReferences.Add("nunit.framework.dll");
            tests.DefineConstraints.Add("UNITY_INCLUDE_TESTS");
            var all = new List<AssemblyDefinition> { rt, core, ed, tests };
            var plan = CompileCheckPlan.For("/", all, PackageVersion.Parse("6000.0"), SentisInstalled, MirrorWithInference, a => false);
            Assert.That(plan.Errors, Is.Empty, string.Join("\n", plan.Errors));
            var r = plan.Checks.Single(c => c.Name == "Rt");
            var e = plan.Checks.Single(c => c.Name == "Ed");
            var t = plan.Checks.Single(c => c.Name == "T");
            Assert.That(r.Excludes, Is.EqualTo(new[] { "Runtime/Core" }), "a nested asmdef's folder is its own assembly");
            Assert.That(plan.Checks.Any(c => c.Asmdef == core), Is.False, "the core is built by DotNet~/EgoMDM.Core");
            Assert.That(e.ProjectReferences, Is.EqualTo(new[]
            {
                CompileCheckPlan.CheckFolder + "/Rt/Rt.csproj", "EgoMDM.Core/EgoMDM.Core.csproj",
                UnityAssemblies.StubProject("UnityEngine"), UnityAssemblies.StubProject("UnityEditor"),
            }));
            Assert.That(e.Defines, Does.Contain("UNITY_EDITOR"));
            Assert.That(t.Defines, Does.Contain("UNITY_INCLUDE_TESTS"));
            Assert.That(t.NUnit, Is.True);
            Assert.That(t.ProjectReferences, Does.Not.Contain(UnityAssemblies.StubProject("Unity.InputSystem")), "not installed here");
            Assert.That(t.ProjectReferences, Does.Not.Contain(UnityAssemblies.StubProject("UnityEditor")));
        }

        [Test]
        public void PlayerCodeWithEditorBlocksIsAlsoCheckedAsTheEditorCompilesIt()
        {
            var rt = Asm("Rt", "Runtime");
            var ed = Asm("Ed", "Editor", "Rt");
            ed.IncludePlatforms.Add("Editor");
            var plan = CompileCheckPlan.For("/", new List<AssemblyDefinition> { rt, ed }, PackageVersion.Parse("6000.0"), SentisInstalled,
                MirrorWithInference, a => true);
            Assert.That(plan.Checks.Select(c => c.Name), Is.EqualTo(new[] { "Rt", "Rt.UNITY_EDITOR", "Ed" }), "editor-only assemblies need no variant");
            var player = plan.Checks[0];
            var inEditor = plan.Checks[1];
            Assert.That(player.Defines, Does.Not.Contain("UNITY_EDITOR"));
            Assert.That(player.ProjectReferences, Does.Not.Contain(UnityAssemblies.StubProject("UnityEditor")));
            Assert.That(inEditor.Defines, Does.Contain("UNITY_EDITOR"));
            Assert.That(inEditor.ProjectReferences, Does.Contain(UnityAssemblies.StubProject("UnityEditor")));
            plan = CompileCheckPlan.For("/", new List<AssemblyDefinition> { rt }, PackageVersion.Parse("6000.0"), SentisInstalled, MirrorWithInference, a => false);
            Assert.That(plan.Checks.Select(c => c.Name), Is.EqualTo(new[] { "Rt" }));
        }

        [Test]
        public void UnsatisfiedConstraintsUnknownReferencesAndUnknownDllsAreErrors()
        {
            var a = Asm("A", "A", "Some.Unknown.Assembly", "GUID:0123456789abcdef0123456789abcdef");
            a.DefineConstraints.Add("UNITY_INCLUDE_TESTS");
            a.OverrideReferences = true;
            a.PrecompiledReferences.Add("Moq.dll");
            var plan = CompileCheckPlan.For("/", new List<AssemblyDefinition> { a }, PackageVersion.Parse("6000.0"), SentisInstalled, MirrorWithInference, a => false);
            Assert.That(plan.Errors, Has.Some.Contains("Some.Unknown.Assembly is neither"));
            Assert.That(plan.Errors, Has.Some.Contains("GUID:0123456789abcdef0123456789abcdef is no asmdef"));
            Assert.That(plan.Errors, Has.Some.Contains("defineConstraint UNITY_INCLUDE_TESTS does not hold"));
            Assert.That(plan.Errors, Has.Some.Contains("Moq.dll has no stand-in"));
        }

        [TestCase("A", new[] { "A" }, true)]
        [TestCase("!A", new[] { "A" }, false)]
        [TestCase("!A", new string[0], true)]
        [TestCase("A || B", new[] { "B" }, true)]
        [TestCase("A || !B", new[] { "B" }, false)]
        public void DefineConstraints(string constraint, string[] defines, bool holds)
        {
            Assert.That(CompileCheckPlan.ConstraintHolds(constraint, defines), Is.EqualTo(holds));
        }

        [Test]
        public void ADriftedProjectIsReportedLineByLine()
        {
            var plan = RealPlan();
            var c = plan.Checks.First();
            string expected = CompileCheckPlan.ProjectText(c);
            string drifted = expected.Replace("UNITY_6000_0_OR_NEWER;", "");
            var d = Drift(expected, drifted);
            Assert.That(d.Count, Is.EqualTo(2), string.Join("\n", d));
            Assert.That(d[0], Does.Contain("UNITY_6000_0_OR_NEWER"));
        }
    }
}
