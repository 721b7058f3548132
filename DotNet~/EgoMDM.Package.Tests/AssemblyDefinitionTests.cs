using System;
using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>The asmdefs decide what Unity compiles with what: a wrong flag here only shows up inside Unity.</summary>
    public class AssemblyDefinitionTests
    {
        static JsonElement Load(string rel)
        {
            string path = Path.Combine(PackageRoot.Path, rel);
            Assert.That(File.Exists(path), Is.True, rel + " is missing");
            using (var doc = JsonDocument.Parse(File.ReadAllText(path)))
                return doc.RootElement.Clone();
        }

        static List<string> Strings(JsonElement asm, string property)
        {
            var list = new List<string>();
            if (asm.TryGetProperty(property, out var array))
                foreach (var e in array.EnumerateArray()) list.Add(e.GetString());
            return list;
        }

        static bool Flag(JsonElement asm, string property) =>
            asm.TryGetProperty(property, out var v) && v.ValueKind == JsonValueKind.True;

        [Test]
        public void CoreHasNoEngineReferencesAndAllowsUnsafeCode()
        {
            var core = Load("Runtime/Core/EgoMDM.Core.asmdef");
            Assert.That(core.GetProperty("name").GetString(), Is.EqualTo("EgoMDM.Core"));
            Assert.That(Flag(core, "noEngineReferences"), Is.True);
            Assert.That(Flag(core, "allowUnsafeCode"), Is.True);
            Assert.That(Strings(core, "references"), Is.Empty, "the core must stay engine-agnostic");
        }

        [Test]
        public void CoreSourcesUseNoEngineNamespace()
        {
            // noEngineReferences makes Unity refuse these; the .NET build would not notice them on its own.
            foreach (string file in Directory.GetFiles(Path.Combine(PackageRoot.Path, "Runtime", "Core"), "*.cs",
                         SearchOption.AllDirectories))
                foreach (string line in File.ReadAllLines(file))
                {
                    string t = line.Trim();
                    Assert.That(t.StartsWith("using UnityEngine", StringComparison.Ordinal) ||
                                t.StartsWith("using UnityEditor", StringComparison.Ordinal) ||
                                t.StartsWith("using Unity.", StringComparison.Ordinal), Is.False, file + ": " + t);
                }
        }

        [Test]
        public void RuntimeReferencesCoreSentisBurstMathematicsCollections()
        {
            var rt = Load("Runtime/EgoMDM.asmdef");
            Assert.That(rt.GetProperty("name").GetString(), Is.EqualTo("EgoMDM"));
            Assert.That(Strings(rt, "references"), Is.SupersetOf(new[]
                { "EgoMDM.Core", "Unity.Sentis", "Unity.Burst", "Unity.Mathematics", "Unity.Collections" }));
            Assert.That(Flag(rt, "noEngineReferences"), Is.False);
            Assert.That(Strings(rt, "includePlatforms"), Is.Empty, "the runtime runs on every platform");
        }

        [Test]
        public void EditorAssemblyIsEditorOnly()
        {
            var ed = Load("Editor/EgoMDM.Editor.asmdef");
            Assert.That(Strings(ed, "includePlatforms"), Is.EqualTo(new[] { "Editor" }));
            Assert.That(Strings(ed, "references"), Does.Contain("EgoMDM.Core"));
        }

        [TestCase("Tests/Editor/EgoMDM.Tests.Editor.asmdef", true)]
        [TestCase("Tests/Runtime/EgoMDM.Tests.Runtime.asmdef", false)]
        public void TestAssembliesCompileOnlyForTestsWithNUnit(string rel, bool editMode)
        {
            var t = Load(rel);
            Assert.That(Strings(t, "defineConstraints"), Does.Contain("UNITY_INCLUDE_TESTS"));
            Assert.That(Flag(t, "overrideReferences"), Is.True);
            Assert.That(Strings(t, "precompiledReferences"), Does.Contain("nunit.framework.dll"));
            Assert.That(Strings(t, "references"), Does.Contain("EgoMDM.Core"));
            Assert.That(Strings(t, "references"), Does.Contain("UnityEngine.TestRunner"));
            Assert.That(Flag(t, "autoReferenced"), Is.False);
            if (editMode)
                Assert.That(Strings(t, "includePlatforms"), Is.EqualTo(new[] { "Editor" }));
            else
                Assert.That(Strings(t, "includePlatforms"), Is.Empty, "PlayMode tests run in players too");
        }

        [Test]
        public void AssemblyNamesAreUniqueAndEveryReferenceResolves()
        {
            var names = new HashSet<string>();
            var files = Directory.GetFiles(PackageRoot.Path, "*.asmdef", SearchOption.AllDirectories);
            // The Unity assemblies that have stubs (and so a compile check can reference them).
            var external = new HashSet<string>(UnityAssemblies.Package.Keys);
            var all = new List<JsonElement>();
            foreach (string f in files)
            {
                string rel = Path.GetRelativePath(PackageRoot.Path, f).Replace('\\', '/');
                if (!UnityAssetListing.IsUnityVisible(rel)) continue;
                var asm = Load(rel);
                Assert.That(names.Add(asm.GetProperty("name").GetString()), Is.True, "duplicate name in " + rel);
                all.Add(asm);
            }
            Assert.That(names.Count, Is.GreaterThanOrEqualTo(5));
            foreach (var asm in all)
                foreach (string r in Strings(asm, "references"))
                    Assert.That(names.Contains(r) || external.Contains(r), Is.True,
                        asm.GetProperty("name").GetString() + " references unknown assembly " + r);
        }
    }
}
