using System;
using System.Collections.Generic;
using System.IO;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    public class MetaFileTests
    {
        const string Fix = "Run `python3 Tools~/generate_metas.py` from the package root and commit the new .meta files.";

        [Test]
        public void EveryUnityAssetOfThePackageHasExactlyOneWellFormedMeta()
        {
            string root = PackageRoot.Path;
            var problems = MetaFileChecker.Check(root, UnityAssetListing.CandidateFiles(root));
            Assert.That(problems, Is.Empty, Fix + "\n" + string.Join("\n", problems));
        }

        [Test]
        public void VisibilityRulesFollowUnity()
        {
            Assert.That(UnityAssetListing.IsUnityVisible("Runtime/Core/Math/Vec3.cs"), Is.True);
            Assert.That(UnityAssetListing.IsUnityVisible("Third Party Notices.md"), Is.True);
            Assert.That(UnityAssetListing.IsUnityVisible("Samples~/HeadlessDemo/Sessions/a.egosession"), Is.True);
            Assert.That(UnityAssetListing.IsUnityVisible("Samples~"), Is.False);
            Assert.That(UnityAssetListing.IsUnityVisible("DotNet~/EgoMDM.Core/EgoMDM.Core.csproj"), Is.False);
            Assert.That(UnityAssetListing.IsUnityVisible("Samples~/VRRig/Old~/x.cs"), Is.False);
            Assert.That(UnityAssetListing.IsUnityVisible(".gitignore"), Is.False);
            Assert.That(UnityAssetListing.IsUnityVisible("Runtime/.hidden/x.cs"), Is.False);
            Assert.That(UnityAssetListing.IsUnityVisible("Runtime/obj/x.cs"), Is.False);
        }

        // The checker itself must catch each fault: fixtures on disk, one fault each.

        [Test]
        public void CheckerAcceptsACompleteFixture()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                f.Folder("Runtime", "22222222222222222222222222222222");
                Assert.That(f.Check(), Is.Empty);
            }
        }

        [Test]
        public void CheckerReportsAMissingMeta()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                f.Asset("Runtime/B.cs", null);
                f.Folder("Runtime", "22222222222222222222222222222222");
                Assert.That(f.Check(), Is.EqualTo(new[] { "missing: Runtime/B.cs.meta" }));
            }
        }

        [Test]
        public void CheckerReportsAMissingFolderMeta()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                Assert.That(f.Check(), Is.EqualTo(new[] { "missing: Runtime.meta" }));
            }
        }

        [Test]
        public void CheckerReportsAnOrphanedMeta()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                f.Folder("Runtime", "22222222222222222222222222222222");
                f.Write("Runtime/Gone.cs.meta", "fileFormatVersion: 2\nguid: 33333333333333333333333333333333\n");
                var problems = f.Check();
                Assert.That(problems.Count, Is.EqualTo(1));
                StringAssert.StartsWith("orphaned: Runtime/Gone.cs.meta", problems[0]);
            }
        }

        [Test]
        public void CheckerReportsADuplicatedGuid()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                f.Asset("Runtime/B.cs", "11111111111111111111111111111111");
                f.Folder("Runtime", "22222222222222222222222222222222");
                var problems = f.Check();
                Assert.That(problems.Count, Is.EqualTo(1));
                StringAssert.StartsWith("duplicated: guid 1111", problems[0]);
            }
        }

        [TestCase("1234")]
        [TestCase("ABCDEF00ABCDEF00ABCDEF00ABCDEF00")]
        [TestCase("1111111111111111111111111111111g")]
        public void CheckerReportsAMalformedGuid(string guid)
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", guid);
                f.Folder("Runtime", "22222222222222222222222222222222");
                var problems = f.Check();
                Assert.That(problems.Count, Is.EqualTo(1));
                StringAssert.StartsWith("malformed: Runtime/A.cs.meta guid", problems[0]);
            }
        }

        [Test]
        public void CheckerReportsAFolderMetaWithoutFolderAsset()
        {
            using (var f = new Fixture())
            {
                f.Asset("Runtime/A.cs", "11111111111111111111111111111111");
                f.Write("Runtime.meta", "fileFormatVersion: 2\nguid: 22222222222222222222222222222222\n");
                var problems = f.Check();
                Assert.That(problems.Count, Is.EqualTo(1));
                StringAssert.Contains("folderAsset", problems[0]);
            }
        }

        [Test]
        public void CheckerIgnoresTildeFoldersButNotSampleContents()
        {
            using (var f = new Fixture())
            {
                f.Asset("DotNet~/X/X.csproj", null);
                f.Asset("Samples~/Demo/a.txt", null);
                var problems = f.Check();
                Assert.That(problems, Is.EquivalentTo(new[] { "missing: Samples~/Demo.meta", "missing: Samples~/Demo/a.txt.meta" }));
            }
        }

        /// <summary>A throw-away package folder outside any git repository (so the checker walks the disk).</summary>
        sealed class Fixture : IDisposable
        {
            readonly string _root = Path.Combine(Path.GetTempPath(), "egomdm-meta-" + Guid.NewGuid().ToString("N"));

            public Fixture() { Directory.CreateDirectory(_root); }

            public void Write(string rel, string text)
            {
                string path = Path.Combine(_root, rel);
                Directory.CreateDirectory(Path.GetDirectoryName(path));
                File.WriteAllText(path, text);
            }

            public void Asset(string rel, string guid)
            {
                Write(rel, "// asset\n");
                if (guid != null) Write(rel + ".meta", "fileFormatVersion: 2\nguid: " + guid + "\n");
            }

            public void Folder(string rel, string guid) =>
                Write(rel + ".meta", "fileFormatVersion: 2\nguid: " + guid + "\nfolderAsset: yes\nDefaultImporter:\n");

            public List<string> Check() => MetaFileChecker.Check(_root, UnityAssetListing.CandidateFiles(_root));

            public void Dispose() { try { Directory.Delete(_root, true); } catch (IOException) { } }
        }
    }
}
