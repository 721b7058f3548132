using System;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The editor's replay window and the CLI share <see cref="SessionReplay"/>: driven as the window drives it
    /// (budgeted updates while playing, seeks back and ahead, an IK change and back), a replay gives the CLI's
    /// poses for the same session and settings, on the bundled model and a bundled sample session.
    /// </summary>
    [NonParallelizable]
    public class ReplayWindowParityTests
    {
        static string SessionPath => Path.Combine(BundledModel.SampleSessions,
            "dataset-2_wave-both-hands_elderly_001.egosession");

        const ulong Seed = 7;

        static BodyTrackerSettings Settings(OnnxMotionModel model)
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = model.Info.DefaultSamplingSteps;
            settings.noiseSeed = Seed;
            return settings;
        }

        static void AssertPose(Reconstruction cli, int frame, in BodyPose pose, string what)
        {
            Span<Vec3> joints = stackalloc Vec3[Skeleton.JointCount];
            pose.CopyPositions(joints);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                double d = Vec3.Distance(joints[j], cli.Joints[frame * Skeleton.JointCount + j]);
                if (!(d <= 1e-5)) Assert.Fail($"{what}: frame {frame} joint {j} is {d} m from the CLI's");
            }
        }

        static double MaxDistance(Reconstruction cli, int frame, in BodyPose pose)
        {
            Span<Vec3> joints = stackalloc Vec3[Skeleton.JointCount];
            pose.CopyPositions(joints);
            double max = 0;
            for (int j = 0; j < Skeleton.JointCount; j++)
                max = Math.Max(max, Vec3.Distance(joints[j], cli.Joints[frame * Skeleton.JointCount + j]));
            return max;
        }

        [Test]
        public void AReplayGivesTheCliPosesForTheSameSessionAndSettings()
        {
            using OnnxMotionModel model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            Session session = SessionReader.ReadFile(SessionPath).Session;
            Reconstruction cli = SessionReconstructor.Run("s", session,
                new BodyTracker(model, model, model.Info, Settings(model)), MaskingMode.None, Seed);
            Assert.That(cli.Frames, Is.GreaterThan(60));

            // The editor's path: its own tracker on the same settings, a caching replay, the window's model.
            Assert.IsTrue(SessionReplay.TryCreate(session, new BodyTracker(model, model, model.Info, Settings(model)), Seed,
                out SessionReplay replay, out string error), error);
            var window = new ReplayWindowModel(replay) { FrameBudget = 5 };
            Assert.AreEqual(cli.Frames, window.FrameCount);

            // Playing: each shown frame, however the budget splits the work, is the CLI's frame.
            window.Play();
            int shown = 0, updates = 0;
            while (window.ShownFrame < window.FrameCount - 1 && updates++ < 100000)
            {
                if (window.Update(1.0 / 30.0) && window.ShownFrame >= 0)
                {
                    AssertPose(cli, window.ShownFrame, window.Replay.CurrentPose, "playing");
                    shown++;
                }
            }
            Assert.AreEqual(window.FrameCount - 1, window.ShownFrame, "the playhead reached the end");
            Assert.That(shown, Is.GreaterThan(10));

            // Seeking back (cached) and an IK change and back (computed again from the start) give the same poses.
            window.Pause();
            window.SetFrame(17);
            window.Complete();
            AssertPose(cli, 17, window.Replay.CurrentPose, "seek back");
            IkSettings ik = replay.Tracker.Settings.ik;
            window.SetIk(IkPresets.Get("Stiff legs"));
            window.SetFrame(window.FrameCount - 1);
            window.Complete();
            Assert.That(MaxDistance(cli, window.FrameCount - 1, window.Replay.CurrentPose), Is.GreaterThan(1e-3),
                "the IK change reached the replay (else the check below would hold trivially)");
            window.SetIk(ik);
            window.SetFrame(window.FrameCount - 1);
            while (window.IsCatchingUp) window.Update(0);
            for (int f = 0; f < window.FrameCount; f++) AssertPose(cli, f, replay.PoseAt(f), "after an IK change and back");
        }
    }
}
