using System;
using System.IO;
using System.Runtime.InteropServices;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The bundled model on ONNX Runtime through both tracker modes on a bundled sample session: the deferred mode
    /// (decode + IK outside the tracker, as the Unity runtime's Burst job does it) gives the immediate mode's poses
    /// bit for bit. The core test (Tests/Editor/Core/Pipeline/DeferredDecodeTests) does the same with a fake model.
    /// </summary>
    public class DeferredDecodeOnnxTests
    {
        static bool SameBytes(BodyPose x, BodyPose y) =>
            MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref x, 1)).SequenceEqual(MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref y, 1)));

        [TestCase(1)]
        [TestCase(2)]
        public void DeferredAndImmediateModesGiveTheSamePosesOnTheBundledModel(int updateEvery)
        {
            string path = Path.Combine(BundledModel.SampleSessions,
                "dataset-2_wave-both-hands_elderly_001.egosession");
            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Session s = r.Session;
            using var model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            var settings = BodyTrackerSettings.For(BodyShape.FromOffsets(s.metadata.restOffsets));
            settings.samplingSteps = 5;
            settings.noiseSeed = 3;
            var immediate = new BodyTracker(model, model, model.Info, settings);
            var deferred = new BodyTracker(model, model, model.Info, settings) { DeferDecode = true };
            immediate.SetTickOrigin(s.frameTimes[0]);
            deferred.SetTickOrigin(s.frameTimes[0]);
            var decoded = new BodyPose[2];
            BodyPose a = default, b = default;
            int next = 0, compared = 0;
            for (int f = 0; f < s.FrameCount; f++)
            {
                double t = s.frameTimes[f];
                while (next < s.samples.Length && s.samples[next].pose.timestamp <= t + 1e-6)
                {
                    DeviceSample d = s.samples[next++];
                    immediate.AddSample((Device)d.device, d.pose);
                    deferred.AddSample((Device)d.device, d.pose);
                }
                if (f % updateEvery != updateEvery - 1) continue;
                immediate.Update(t + 1e-7);
                deferred.Update(t + 1e-7);
                int n = deferred.PendingDecodeCount;
                for (int i = 0; i < n; i++) DecodeRequest.Decode(deferred.PendingDecode(i), ref decoded[i]);
                deferred.CompleteDecode(decoded.AsSpan(0, n));
                Assert.IsTrue(SameBytes(immediate.CurrentPose, deferred.CurrentPose), "frame " + f);
                double display = t - 1.0 / 90.0;
                immediate.Sample(display, ref a);
                deferred.Sample(display, ref b);
                Assert.IsTrue(SameBytes(a, b), "interpolated, frame " + f);
                compared++;
            }
            Assert.Greater(compared, 100);
            Assert.AreEqual(immediate.Counters.ticks, deferred.Counters.ticks);
        }
    }
}
