using System;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>`egomdm netsim` and its replay: a session streamed as a remote player, on the bundled model and a
    /// bundled sample session.</summary>
    [NonParallelizable]
    public class NetSimTests
    {
        static string SessionPath => Path.Combine(BundledModel.SampleSessions,
            "dataset-2_wave-both-hands_elderly_001.egosession");

        static BodyTracker Create(OnnxMotionModel model)
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = model.Info.DefaultSamplingSteps;
            return new BodyTracker(model, model, model.Info, settings);
        }

        static double MeanDistance(Vec3[] a, Vec3[] b, int fromFrame)
        {
            double sum = 0;
            int n = 0;
            for (int i = fromFrame * Skeleton.JointCount; i < a.Length; i++) { sum += Vec3.Distance(a[i], b[i]); n++; }
            return sum / n;
        }

        [Test]
        public void WithoutLossTheRemoteBodyIsTheLocalOne()
        {
            using OnnxMotionModel model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            BodyTracker tracker = Create(model);
            Session session = SessionReader.ReadFile(SessionPath).Session;
            Reconstruction local = SessionReconstructor.Run("s", session, tracker, MaskingMode.None, 5);
            NetworkReplayResult remote = NetworkReplay.Run("s", session, tracker, new LossyChannelSettings { latency = 0.03 }, 1,
                RemotePlayerReceiverSettings.Default, 5);
            Assert.AreEqual(0, remote.FirstFrame);
            Assert.AreEqual(0, remote.UnplayedFrames);
            // Only the quantisation and the receiver's resampling separate them.
            Assert.That(MeanDistance(remote.Joints, local.Joints, 0), Is.LessThan(0.003));
            Assert.AreEqual(0, remote.Receiver.Dropped);
            double perMessage = (double)remote.Bytes / remote.Messages;
            Assert.That(perMessage, Is.InRange((double)PlayerMessage.FrameSize, PlayerMessage.FrameSize + 3.0),
                "frames; the body three times at the start, then once a second");
            Assert.That(remote.MeanLag, Is.InRange(0.03, 0.15));
        }

        [Test]
        public void ALossyJitteryRunIsSeededAndStaysNearTheLocalBody()
        {
            using OnnxMotionModel model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            BodyTracker tracker = Create(model);
            Session session = SessionReader.ReadFile(SessionPath).Session;
            Reconstruction local = SessionReconstructor.Run("s", session, tracker, MaskingMode.None, 5);
            var channel = new LossyChannelSettings { loss = 0.2, latency = 0.03, jitter = 0.1, duplicate = 0.05, corruption = 0.02 };
            NetworkReplayResult a = NetworkReplay.Run("s", session, tracker, channel, 9, RemotePlayerReceiverSettings.Default, 5);
            NetworkReplayResult b = NetworkReplay.Run("s", session, tracker, channel, 9, RemotePlayerReceiverSettings.Default, 5);
            CollectionAssert.AreEqual(a.Joints, b.Joints, "one seed, one run");
            Assert.That(a.ChannelLost, Is.GreaterThan(0));
            Assert.That(a.ChannelReordered, Is.GreaterThan(0));
            Assert.That(a.Receiver.duplicates, Is.GreaterThan(0));
            Assert.That(a.Receiver.badChecksum, Is.GreaterThan(0), "corrupted messages are refused by the CRC");
            Assert.That(MeanDistance(a.Joints, local.Joints, a.FirstFrame), Is.LessThan(0.02));
        }

        [Test]
        public void TheVerbPrintsOneTableAndRefusesBadOptions()
        {
            Assert.AreEqual(ExitCode.Ok, CliRunner.Run(out string help, out _, "netsim", "--help"));
            StringAssert.StartsWith("usage: egomdm netsim", help);
            Assert.AreEqual(ExitCode.Ok, CliRunner.Run(out string o, out string e, "netsim", SessionPath, "--loss", "0,20", "--jitter", "50"), e);
            StringAssert.Contains("vs local", o);
            StringAssert.Contains("local", o);
            Assert.AreEqual(3, o.Split(new[] { "network" }, StringSplitOptions.None).Length, "two network rows:\n" + o);
            Assert.AreEqual(ExitCode.Usage, CliRunner.Run(out _, out e, "netsim", SessionPath, "--loss", "150"));
            StringAssert.Contains("--loss", e);
            Assert.AreEqual(ExitCode.Usage, CliRunner.Run(out _, out _, "netsim"));
        }
    }
}
