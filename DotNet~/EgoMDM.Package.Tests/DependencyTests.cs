using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>The pins resolve: nothing below what a dependency requires, every dependency's sources mirrored.</summary>
    public class DependencyTests
    {
        static JsonElement Load(string rel)
        {
            using (var doc = JsonDocument.Parse(File.ReadAllText(Path.Combine(PackageRoot.Path, rel))))
                return doc.RootElement.Clone();
        }

        static Dictionary<string, Dictionary<string, string>> RealPins() => new Dictionary<string, Dictionary<string, string>>
        {
            ["package.json"] = DependencyCheck.Dependencies(Load("package.json")),
            ["Packages/manifest.json"] = DependencyCheck.Dependencies(Load("Packages/manifest.json")),
        };

        static PackageVersion PackageUnity => PackageVersion.Parse(Load("package.json").GetProperty("unity").GetString());

        [Test]
        public void EveryPinMeetsWhatTheDependenciesRequire()
        {
            var r = DependencyCheck.Check(RealPins(), PackageUnity, UnityPackageMirror.Packages, "com.egomdm.body");
            Assert.That(r.Problems, Is.Empty, string.Join("\n", r.Problems));
            // Not vacuous: Sentis, Collections and OpenXR's manifests were read and their requirements compared.
            Assert.That(r.Checked, Has.Some.StartsWith("com.unity.sentis -> com.unity.burst@1.8.17"));
            Assert.That(r.Checked, Has.Some.StartsWith("com.unity.collections -> com.unity.burst@1.8.25"));
            Assert.That(r.Checked, Has.Some.StartsWith("com.unity.collections -> com.unity.test-framework@1.4.6"));
            Assert.That(r.Checked, Has.Some.StartsWith("com.unity.xr.openxr -> com.unity.inputsystem@1.6.3"));
            TestContext.WriteLine(string.Join("\n", r.Checked));
        }

        [Test]
        public void AcceptedExceptionsAreStillNeeded()
        {
            var r = DependencyCheck.Check(RealPins(), PackageUnity, UnityPackageMirror.Packages, "com.egomdm.body");
            Assert.That(r.UnmirroredSeen, Is.EquivalentTo(DependencyCheck.AcceptedUnmirrored.Keys));
            foreach (string name in DependencyCheck.AcceptedMirrorVersions.Keys)
                Assert.That(UnityPackageMirror.Packages[name].Version, Is.Not.EqualTo(RealPins()["package.json"][name]), name);
        }

        [Test]
        public void SentisIsTheRuntimeAndInferenceEngineIsNotADependency()
        {
            // They declare the same types under two names and cannot be installed side by side; Inference Engine
            // is reached through the Runtime asmdef's versionDefine instead.
            var deps = RealPins()["package.json"];
            Assert.That(deps.ContainsKey("com.unity.sentis"), Is.True);
            Assert.That(deps.ContainsKey("com.unity.ai.inference"), Is.False);
        }

        [Test]
        public void InputSystemIsTestableForInputTestFixture()
        {
            var testables = Load("Packages/manifest.json").GetProperty("testables").EnumerateArray().Select(e => e.GetString()).ToList();
            Assert.That(testables, Does.Contain("com.egomdm.body"));
            Assert.That(testables, Does.Contain("com.unity.inputsystem"));
        }

        // The check must be able to fail: the old pins, each kind of problem.

        static MirroredPackage Fake(string name, string version, string manifestJson)
        {
            using (var doc = JsonDocument.Parse(manifestJson))
                return new MirroredPackage { Name = name, Version = version, Folder = "", Manifest = doc.RootElement.Clone() };
        }

        [Test]
        public void TheOldPinsAreRejected()
        {
            var pins = RealPins();
            pins["package.json"]["com.unity.burst"] = "1.8.13";
            pins["Packages/manifest.json"]["com.unity.test-framework"] = "1.4.3";
            pins["package.json"]["com.unity.xr.openxr"] = "1.10.0";
            var r = DependencyCheck.Check(pins, PackageUnity, UnityPackageMirror.Packages, "com.egomdm.body");
            Assert.That(r.Problems, Has.Some.Contains("com.unity.sentis@2.1.3 requires com.unity.burst 1.8.17 but package.json pins 1.8.13"));
            Assert.That(r.Problems, Has.Some.Contains("com.unity.collections@2.6.4 requires com.unity.burst 1.8.25"));
            Assert.That(r.Problems, Has.Some.Contains("com.unity.collections@2.6.4 requires com.unity.test-framework 1.4.6 but Packages/manifest.json pins 1.4.3"));
            Assert.That(r.Problems, Has.Some.Contains("com.unity.xr.openxr is installed at 1.10.0 but shared/ mirrors 1.16.1"));
        }

        [Test]
        public void MissingSourcesAndAHighUnityFloorAreRejected()
        {
            var mirror = new Dictionary<string, MirroredPackage>
            {
                ["com.a"] = Fake("com.a", "1.0.0", "{\"unity\":\"6000.1\",\"unityRelease\":\"0b2\",\"dependencies\":{\"com.b\":\"2.0.0\",\"com.unity.modules.xr\":\"1.0.0\"}}"),
            };
            var pins = new Dictionary<string, Dictionary<string, string>>
            {
                ["package.json"] = new Dictionary<string, string> { ["com.a"] = "1.0.0", ["com.missing"] = "1.0.0", ["com.unity.modules.xr"] = "1.0.0" },
            };
            var r = DependencyCheck.Check(pins, PackageVersion.Parse("6000.0"), mirror, "self");
            Assert.That(r.Problems, Has.Some.Contains("com.missing (pinned in package.json) has no sources"));
            Assert.That(r.Problems, Has.Some.Contains("com.a@1.0.0 needs Unity 6000.1.0b2 but the package declares 6000.0"));
            Assert.That(r.Problems, Has.Some.Contains("com.b@2.0.0 is required but has no sources"));
            Assert.That(r.Problems.Count, Is.EqualTo(3), string.Join("\n", r.Problems));
            // The same package under a Unity version that meets the floor passes that part.
            r = DependencyCheck.Check(pins, PackageVersion.Parse("6000.1.0f1"), mirror, "self");
            Assert.That(r.Problems.Count, Is.EqualTo(2), string.Join("\n", r.Problems));
        }

        [Test]
        public void UnpinnedTransitiveDependenciesResolveToTheHighestRequirement()
        {
            var mirror = new Dictionary<string, MirroredPackage>
            {
                ["com.a"] = Fake("com.a", "1.0.0", "{\"dependencies\":{\"com.c\":\"1.2.0\"}}"),
                ["com.b"] = Fake("com.b", "1.0.0", "{\"dependencies\":{\"com.c\":\"1.5.0\"}}"),
                ["com.c"] = Fake("com.c", "1.5.0", "{}"),
            };
            var pins = new Dictionary<string, Dictionary<string, string>>
                { ["package.json"] = new Dictionary<string, string> { ["com.a"] = "1.0.0", ["com.b"] = "1.0.0" } };
            var r = DependencyCheck.Check(pins, PackageVersion.Parse("6000.0"), mirror, "self");
            Assert.That(r.Problems, Is.Empty, string.Join("\n", r.Problems));
            // Pinning the shared dependency low is the mistake the check exists for.
            pins["package.json"]["com.c"] = "1.4.9";
            r = DependencyCheck.Check(pins, PackageVersion.Parse("6000.0"), mirror, "self");
            Assert.That(r.Problems, Has.Some.Contains("com.b@1.0.0 requires com.c 1.5.0 but package.json pins 1.4.9"));
        }

        // The version order itself.

        [TestCase("1.8.13", "1.8.17", -1)]
        [TestCase("1.8.25", "1.8.17", 1)]
        [TestCase("1.10.0", "1.9.9", 1)] // numeric, not lexical
        [TestCase("1.16.1", "1.16.1", 0)]
        [TestCase("2.0.0-pre.1", "2.0.0", -1)]
        [TestCase("2.0.0-pre.2", "2.0.0-pre.10", -1)]
        [TestCase("2.0.0-exp.1", "2.0.0-pre.1", -1)]
        [TestCase("1.0.0-alpha", "1.0.0-alpha.1", -1)]
        [TestCase("1.0.0-1", "1.0.0-alpha", -1)] // numeric identifiers before alphanumeric
        [TestCase("1.0.0+build.5", "1.0.0", 0)]
        [TestCase("6000.0", "6000.0.0", 0)]
        [TestCase("2022.3.11f1", "6000.0", -1)]
        [TestCase("6000.0.0b2", "6000.0", -1)]
        [TestCase("6000.0.0a9", "6000.0.0b1", -1)]
        [TestCase("6000.0.23f1", "6000.0.22f1", 1)]
        public void VersionsCompareAsSemVer(string a, string b, int expected)
        {
            Assert.That(System.Math.Sign(PackageVersion.Parse(a).CompareTo(PackageVersion.Parse(b))), Is.EqualTo(expected));
            Assert.That(System.Math.Sign(PackageVersion.Parse(b).CompareTo(PackageVersion.Parse(a))), Is.EqualTo(-expected));
        }

        [TestCase("")]
        [TestCase("1.x")]
        [TestCase("1.2.3.4")]
        [TestCase("1.2.3-")]
        [TestCase("v1.2")]
        public void MalformedVersionsAreRejected(string text)
        {
            Assert.That(PackageVersion.TryParse(text, out _), Is.False);
        }

        [TestCase("", "0.0.1", true)]
        [TestCase("2.2.0", "2.2.1", true)]
        [TestCase("2.2.0", "2.1.9", false)]
        [TestCase("[2.0,3.0)", "2.9.9", true)]
        [TestCase("[2.0,3.0)", "3.0.0", false)]
        [TestCase("(2.0,3.0]", "2.0.0", false)]
        [TestCase("(2.0,3.0]", "3.0.0", true)]
        [TestCase("[1.4.6]", "1.4.6", true)]
        [TestCase("[1.4.6]", "1.4.7", false)]
        [TestCase("(,2.0)", "1.0.0", true)]
        [TestCase("[2.0,]", "9.0.0", true)]
        public void VersionDefineExpressions(string expression, string version, bool expected)
        {
            Assert.That(PackageVersion.Satisfies(expression, PackageVersion.Parse(version)), Is.EqualTo(expected));
        }
    }
}
