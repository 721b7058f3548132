using System;
using System.Collections.Generic;
using System.IO;
using System.Text.Json;
using System.Text.RegularExpressions;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    public class PackageManifestTests
    {
        static JsonElement Load(string rel)
        {
            using (var doc = JsonDocument.Parse(File.ReadAllText(Path.Combine(PackageRoot.Path, rel))))
                return doc.RootElement.Clone();
        }

        [Test]
        public void PackageJsonNamesThePackageAndItsUnityVersion()
        {
            var p = Load("package.json");
            Assert.That(p.GetProperty("name").GetString(), Is.EqualTo("com.egomdm.body"));
            Assert.That(p.GetProperty("displayName").GetString(), Is.Not.Empty);
            Assert.That(p.GetProperty("version").GetString(), Does.Match(@"^\d+\.\d+\.\d+(-[0-9A-Za-z.]+)?$"));
            // Sentis 2.1 is released for Unity 6 (6000.0) only; an older floor would let the install fail.
            Assert.That(p.GetProperty("unity").GetString(), Is.EqualTo("6000.0"));
        }

        [TestCase("com.unity.sentis", @"^2\.1\.\d+$")]
        [TestCase("com.unity.burst", @"^1\.8\.\d+$")]
        [TestCase("com.unity.mathematics", @"^1\.3\.\d+$")]
        [TestCase("com.unity.collections", @"^2\.\d+\.\d+$")]
        [TestCase("com.unity.modules.xr", @"^1\.0\.0$")]
        [TestCase("com.unity.xr.openxr", @"^1\.\d+\.\d+$")]
        [TestCase("com.unity.inputsystem", @"^1\.\d+\.\d+$")]
        [TestCase("com.unity.xr.core-utils", @"^2\.\d+\.\d+$")]
        public void PackageJsonDependsOn(string package, string versionPattern)
        {
            var deps = Load("package.json").GetProperty("dependencies");
            Assert.That(deps.TryGetProperty(package, out var v), Is.True, package + " missing from dependencies");
            Assert.That(v.GetString(), Does.Match(versionPattern));
        }

        [Test]
        public void DeclaredSamplesExistUnderSamplesFolder()
        {
            var samples = Load("package.json").GetProperty("samples");
            // Every folder under Samples~ is declared, once (an undeclared one never reaches a user).
            var folders = new List<string>();
            foreach (string d in Directory.GetDirectories(Path.Combine(PackageRoot.Path, "Samples~")))
                folders.Add("Samples~/" + Path.GetFileName(d));
            var declared = new List<string>();
            foreach (var s in samples.EnumerateArray()) declared.Add(s.GetProperty("path").GetString());
            folders.Sort(StringComparer.Ordinal);
            declared.Sort(StringComparer.Ordinal);
            Assert.That(declared, Is.EqualTo(folders));
            foreach (var s in samples.EnumerateArray())
            {
                string path = s.GetProperty("path").GetString();
                Assert.That(path, Does.StartWith("Samples~/"));
                Assert.That(s.GetProperty("displayName").GetString(), Is.Not.Empty);
                Assert.That(Directory.Exists(Path.Combine(PackageRoot.Path, path)), Is.True, path + " does not exist");
                Assert.That(Directory.GetFiles(Path.Combine(PackageRoot.Path, path), "*", SearchOption.AllDirectories),
                    Is.Not.Empty, path + " is empty (git would drop it)");
            }
        }

        [Test]
        public void HostProjectEmbedsThePackageAsTestable()
        {
            var m = Load("Packages/manifest.json");
            Assert.That(m.GetProperty("dependencies").GetProperty("com.egomdm.body").GetString(), Is.EqualTo("file:../"));
            Assert.That(m.GetProperty("dependencies").TryGetProperty("com.unity.test-framework", out _), Is.True);
            Assert.That(m.GetProperty("testables")[0].GetString(), Is.EqualTo("com.egomdm.body"));
        }

        [TestCase("README.md")]
        [TestCase("CHANGELOG.md")]
        [TestCase("LICENSE.md")]
        [TestCase("Third Party Notices.md")]
        public void RootDocumentExists(string name)
        {
            Assert.That(File.Exists(Path.Combine(PackageRoot.Path, name)), Is.True);
        }

        [Test]
        public void NoticesCarryTheRequiredAttributions()
        {
            string text = File.ReadAllText(Path.Combine(PackageRoot.Path, "Third Party Notices.md"));
            StringAssert.Contains("arXiv 2306.08861", text);
            StringAssert.Contains("CC BY-NC 4.0", text);
            StringAssert.Contains("The data used in this project was obtained from mocap.cs.cmu.edu.", text);
            StringAssert.Contains("NSF EIA-0196217", text);
            Assert.That(Regex.IsMatch(File.ReadAllText(Path.Combine(PackageRoot.Path, "LICENSE.md")), "^MIT License"), Is.True);
        }
    }
}
