using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using EgoMDM.Editor;
using NUnit.Framework;
using UnityEditor;

namespace EgoMDM.Tests.Editor.Tools
{
    /// <summary>The .egosession importer on the bundled sessions, a damaged copy and a newer format version.</summary>
    public class SessionImporterTests
    {
        [TearDown] public void TearDown() => ToolTestFiles.DeleteScratch();

        [Test]
        public void TheBundledSessionsImportAsSessionAssetsWithTheirSummary()
        {
            foreach (string file in ToolTestFiles.SampleSessions())
            {
                string path = ToolTestFiles.Import(Path.GetFileName(file), File.ReadAllBytes(file));
                var asset = AssetDatabase.LoadAssetAtPath<EgoSessionAsset>(path);
                Assert.IsNotNull(asset, path);
                Assert.IsTrue(asset.isReadable, asset.error);
                Assert.AreEqual(0, asset.damage.Count, path);
                Assert.IsTrue(asset.canReplay, path);
                Assert.IsTrue(asset.hasGroundTruth, path);
                Assert.AreEqual(3, asset.devices.Count, path);
                Assert.Greater(asset.duration, 0.0, path);
                SessionReadResult read = SessionReader.ReadFile(file);
                Assert.AreEqual(read.Session.FrameCount, asset.groundTruthFrames, path);
                Assert.AreEqual(read.Session.metadata.GetTag("licence"), asset.licence, path);
            }
        }

        [Test]
        public void ADamagedSessionImportsWithItsDamageListedAndAWarningPerFinding()
        {
            byte[] bytes = ToolTestFiles.DamagedSample();
            string path = ToolTestFiles.Import("damaged.egosession", bytes);
            var asset = AssetDatabase.LoadAssetAtPath<EgoSessionAsset>(path);
            Assert.IsNotNull(asset);
            Assert.IsTrue(asset.isReadable);
            Assert.Greater(asset.damage.Count, 0);

            var warnings = new List<string>();
            var direct = UnityEngine.ScriptableObject.CreateInstance<EgoSessionAsset>();
            EgoSessionImporter.Import(path, direct, warnings.Add);
            Assert.AreEqual(1 + direct.damage.Count, warnings.Count, string.Join("\n", warnings));
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(path), "the importer never writes the file");
        }

        [Test]
        public void ANewerFormatVersionImportsAsAnAssetThatSaysWhyAndIsKept()
        {
            byte[] bytes = File.ReadAllBytes(ToolTestFiles.SampleSessions()[0]);
            bytes[8] = 2;
            LittleEndian.WriteU32(bytes, 12, Crc32.Compute(new System.ReadOnlySpan<byte>(bytes, 0, 12)));
            string path = ToolTestFiles.Import("newer.egosession", bytes);
            var asset = AssetDatabase.LoadAssetAtPath<EgoSessionAsset>(path);
            Assert.IsNotNull(asset, "an asset, not a failed import");
            Assert.IsFalse(asset.isReadable);
            StringAssert.Contains("version 2.0", asset.error);
            Assert.IsFalse(asset.canReplay);
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(path));
        }
    }
}
