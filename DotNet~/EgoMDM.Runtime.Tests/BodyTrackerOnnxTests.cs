using System;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>The whole per-frame pipeline on ONNX Runtime: allocation-free, finite, deterministic per seed.</summary>
    public class BodyTrackerOnnxTests
    {
        static void Run(BodyTracker tracker, int from, int to, ref BodyPose display)
        {
            for (int i = from; i < to; i++)
            {
                double t = i / 72.0;
                var head = new Vec3(0.3f * (float)Math.Sin(t), 1.62f, 0.4f * (float)t);
                Quat yaw = Quat.YawRotation(0.2f * (float)Math.Sin(0.5 * t));
                tracker.AddSample(Device.Head, new DevicePose(head, yaw, true, t));
                tracker.AddSample(Device.LeftController, new DevicePose(head + yaw * new Vec3(-0.25f, -0.45f, 0.3f), yaw, i % 200 < 150, t));
                tracker.AddSample(Device.RightController, new DevicePose(head + yaw * new Vec3(0.25f, -0.45f, 0.3f), yaw, true, t));
                tracker.Update(t);
                tracker.Sample(t - 1.0 / 60.0, ref display);
            }
        }

        static BodyTracker Create(OnnxMotionModel model, ulong seed)
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = 5;
            settings.noiseSeed = seed;
            return new BodyTracker(model, model, model.Info, settings);
        }

        [Test]
        public void SteadyStateFramesAllocateNothingOnOnnxRuntime()
        {
            using var f = new TinyModelFolder().Write();
            using var model = OnnxMotionModel.Load(f.Path);
            var tracker = Create(model, 1);
            var display = new BodyPose();
            Run(tracker, 0, 200, ref display);
            long before = GC.GetAllocatedBytesForCurrentThread();
            Run(tracker, 200, 700, ref display);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.Less(allocated, 500, "bytes over 500 frames (416 ticks x 6 network calls)");
            Assert.Greater(tracker.Counters.ticks, 550);
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.IsTrue(display.Position(j).IsFinite);
        }

        [Test]
        public void TheSameSeedReproducesTheSamePoses()
        {
            using var f = new TinyModelFolder().Write();
            using var model = OnnxMotionModel.Load(f.Path);
            var a = Create(model, 9);
            var pa = new BodyPose();
            Run(a, 0, 100, ref pa);
            Vec3 wristA = a.CurrentPose.Position(20);
            a.Reset();
            Run(a, 0, 100, ref pa);
            Assert.AreEqual(wristA, a.CurrentPose.Position(20), "Reset replays the session exactly");
            var b = Create(model, 10);
            var pb = new BodyPose();
            Run(b, 0, 100, ref pb);
            Assert.AreNotEqual(wristA, b.CurrentPose.Position(20), "another seed, another sample");
        }
    }
}
