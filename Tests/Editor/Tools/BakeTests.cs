using System.IO;
using EgoMDM.Core;
using EgoMDM.Editor;
using NUnit.Framework;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Tools
{
    /// <summary>The clip and BVH bakes of a replayed sample on the body prefab's avatar.</summary>
    public class BakeTests
    {
        EgoMDMBody m_Body;
        string m_Temp;

        [SetUp] public void SetUp()
        {
            m_Body = ToolTestFiles.InstantiateBody();
            m_Temp = Path.Combine(Path.GetTempPath(), "egomdm-bake-" + System.Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Temp);
        }

        [TearDown] public void TearDown()
        {
            ReplaySession.Active?.Dispose();
            if (m_Body != null) Object.DestroyImmediate(m_Body.gameObject);
            if (Directory.Exists(m_Temp)) Directory.Delete(m_Temp, true);
            ToolTestFiles.DeleteScratch();
        }

        [Test]
        public void AReplayedRangeBakesToAHumanoidClipWithRootAndMuscleCurves()
        {
            Assert.IsTrue(ReplaySession.TryOpen(ToolTestFiles.SampleSessions()[0], m_Body, null, null, out ReplaySession s, out string error), error);
            var range = new FrameRange(0, 30);
            Assert.IsTrue(ReplayBaker.TrySample(s, range, null, out HumanoidCurveSet set, out error), error);
            Assert.AreEqual(30, set.FrameCount);
            foreach (float v in set.Muscles) Assert.IsFalse(float.IsNaN(v));
            AnimationClip clip = ReplayBaker.BuildClip(set, BakeSettings.Default);
            EditorCurveBinding[] bindings = AnimationUtility.GetCurveBindings(clip);
            Assert.AreEqual(7 + HumanTrait.MuscleCount, bindings.Length);
            Assert.IsTrue(System.Array.Exists(bindings, b => b.propertyName == "RootT.x"));
            Assert.IsTrue(System.Array.Exists(bindings, b => b.propertyName == "LeftHand.Thumb.1 Stretched"));

            ToolTestFiles.CreateScratch();
            string asset = ToolTestFiles.ScratchFolder + "/bake.anim";
            Assert.IsTrue(ReplayBaker.TryBakeClip(s, range, BakeSettings.Default, asset, null, out AnimationClip saved, out error), error);
            Assert.IsNotNull(AssetDatabase.LoadAssetAtPath<AnimationClip>(asset));
        }

        [Test]
        public void ABvhBakeWritesTheRangeAndACancelledOneLeavesTheOldFile()
        {
            Assert.IsTrue(ReplaySession.TryOpen(ToolTestFiles.SampleSessions()[0], m_Body, null, null, out ReplaySession s, out string error), error);
            string path = Path.Combine(m_Temp, "take.bvh");
            Assert.IsTrue(ReplayBaker.TryBakeBvh(s, new FrameRange(0, 20), path, null, out error), error);
            StringAssert.Contains("Frames: 20", File.ReadAllText(path));
            string before = File.ReadAllText(path);
            Assert.IsFalse(ReplayBaker.TryBakeBvh(s, new FrameRange(0, 40), path, (what, p) => p < 0.5f, out error), "cancelled while writing");
            StringAssert.Contains("cancelled", error);
            Assert.AreEqual(before, File.ReadAllText(path));
            Assert.IsFalse(ReplayBaker.TryBakeBvh(s, new FrameRange(0, 200), path, (what, p) => p < 0.3f, out error), "cancelled while computing");
            StringAssert.Contains("cancelled", error);
            Assert.AreEqual(before, File.ReadAllText(path));
            Assert.AreEqual(1, Directory.GetFiles(m_Temp).Length, "no fragment left");
        }
    }
}
