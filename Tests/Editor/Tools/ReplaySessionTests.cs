using System.IO;
using EgoMDM.Core;
using EgoMDM.Editor;
using NUnit.Framework;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Tools
{
    /// <summary>The replay window's session on the package's body prefab and model (Sentis on the CPU, edit mode).</summary>
    public class ReplaySessionTests
    {
        EgoMDMBody m_Body;
        string m_Temp;

        [SetUp] public void SetUp()
        {
            m_Body = ToolTestFiles.InstantiateBody();
            m_Temp = Path.Combine(Path.GetTempPath(), "egomdm-tools-" + System.Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(m_Temp);
        }

        [TearDown] public void TearDown()
        {
            ReplaySession.Active?.Dispose();
            if (m_Body != null) Object.DestroyImmediate(m_Body.gameObject);
            if (Directory.Exists(m_Temp)) Directory.Delete(m_Temp, true);
        }

        [Test]
        public void ASampleReplaysThroughTheModelWithGhostsAndMetricsAndClosesCleanly()
        {
            string path = ToolTestFiles.SampleSessions()[0];
            Assert.IsTrue(ReplaySession.TryOpen(path, m_Body, null, "Stiff legs", out ReplaySession s, out string error), error);
            Assert.AreSame(s, ReplaySession.Active);
            ReplayWindowModel m = s.Model;
            Assert.IsNotNull(m.Comparison);
            Assert.IsTrue(m.ShowGroundTruth);
            m.SetFrame(20);
            for (int i = 0; i < 100 && m.IsCatchingUp; i++) m.Update(0.0);
            Assert.AreEqual(20, m.ShownFrame);
            s.ApplyPose();
            BodyPose pose = m.Replay.CurrentPose;
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.IsTrue(pose.Position(j).IsFinite, "joint " + j);
            m.MarkRange(0, 20);
            Assert.IsTrue(m.TryGetMetrics(out MetricResults r, out MetricResults? c, out error), error);
            Assert.AreEqual(21, r.frames);
            Assert.IsTrue(c.HasValue);
            m.SimulateLoss(Device.LeftController, new FrameRange(0, 21));
            Assert.IsFalse(m.Replay.ControllerTracked(Device.LeftController, 10));
            s.Dispose();
            Assert.IsNull(ReplaySession.Active);
        }

        [Test]
        public void BadInputIsRefusedWithAMessageAndNothingOpens()
        {
            string newer = Path.Combine(m_Temp, "newer.egosession");
            byte[] bytes = File.ReadAllBytes(ToolTestFiles.SampleSessions()[0]);
            bytes[8] = 2;
            LittleEndian.WriteU32(bytes, 12, Crc32.Compute(new System.ReadOnlySpan<byte>(bytes, 0, 12)));
            File.WriteAllBytes(newer, bytes);
            Assert.IsFalse(ReplaySession.TryOpen(newer, m_Body, null, null, out _, out string error));
            StringAssert.Contains("version 2.0", error);
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(newer));

            Session headless = SessionReader.ReadFile(ToolTestFiles.SampleSessions()[0]).Session;
            headless.samples = System.Array.FindAll(headless.samples, x => x.device != 0);
            string noHead = Path.Combine(m_Temp, "nohead.egosession");
            File.WriteAllBytes(noHead, SessionWriter.ToBytes(headless));
            Assert.IsFalse(ReplaySession.TryOpen(noHead, m_Body, null, null, out _, out error));
            StringAssert.Contains("no head samples", error);

            m_Body.modelManifest = null;
            Assert.IsFalse(ReplaySession.TryOpen(ToolTestFiles.SampleSessions()[0], m_Body, null, null, out _, out error));
            Assert.IsNotEmpty(error);
            Assert.IsFalse(ReplaySession.TryOpen(ToolTestFiles.SampleSessions()[0], null, null, null, out _, out error));
            Assert.IsNull(ReplaySession.Active);
        }

        [Test]
        public void ADamagedSessionOpensWithItsWarning()
        {
            string path = Path.Combine(m_Temp, "damaged.egosession");
            File.WriteAllBytes(path, ToolTestFiles.DamagedSample());
            Assert.IsTrue(ReplaySession.TryOpen(path, m_Body, null, null, out ReplaySession s, out string error), error);
            StringAssert.Contains("damaged", s.DamageWarning);
        }

        [Test]
        public void IkChangesInTheInspectorReachTheReplay()
        {
            Assert.IsTrue(ReplaySession.TryOpen(ToolTestFiles.SampleSessions()[0], m_Body, null, null, out ReplaySession s, out string error), error);
            s.Model.SetFrame(10);
            s.Model.Complete();
            Vec3 before = s.Model.Replay.CurrentPose.Position(Skeleton.LimbMid(Limb.LeftLeg));
            EgoMDMBodySettings settings = m_Body.settings;
            settings.ik = IkPresets.Get("Seated");
            m_Body.settings = settings;
            EgoMDMBodyEditor.ApplyLive(m_Body);
            s.Model.Complete();
            Vec3 after = s.Model.Replay.CurrentPose.Position(Skeleton.LimbMid(Limb.LeftLeg));
            Assert.AreNotEqual(before, after, "the knee follows the seated preset (bent at least 60 degrees, feet planted)");
        }
    }
}
