using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SessionReplayTests
    {
        const int J = Skeleton.JointCount;

        static SessionReplay Replay(Session s, bool cache = true, ulong seed = 11) => new SessionReplay(s, ReplayTestData.Tracker(), seed, cache);

        [Test]
        public void TicksOnTheGroundTruthsFramesOrEvery60thOfASecondWithoutIt()
        {
            Session truth = ReplayTestData.Walk(2.0);
            SessionReplay a = Replay(truth);
            Assert.AreEqual(truth.FrameCount, a.FrameCount);
            Assert.AreEqual(truth.frameTimes[17], a.FrameTime(17));

            Session free = ReplayTestData.Walk(2.0, groundTruth: false);
            SessionReplay b = Replay(free);
            // Head samples from 5 s to 5 + 144/72 s: a tick every 1/60 s, both ends included.
            Assert.AreEqual(121, b.FrameCount);
            Assert.AreEqual(5.0 + 120 / 60.0, b.FrameTime(120), 1e-12);
        }

        [Test]
        public void SeekingAnywhereGivesTheFramesOfAWholeRun([Values(true, false)] bool cache)
        {
            Session s = ReplayTestData.Walk(2.0);
            BodyPose[] reference = ReplayTestData.RunAll(Replay(s));
            SessionReplay r = Replay(s, cache);
            Assert.AreEqual(-1, r.CurrentFrame);
            foreach (int f in new[] { 50, 10, 99, 100, 0, 120, 75, 75, 3 })
            {
                r.Seek(f);
                Assert.AreEqual(f, r.CurrentFrame);
                Assert.IsTrue(ReplayTestData.Same(reference[f], r.CurrentPose), $"frame {f} after seeking (cache {cache})");
            }
            // The poses differ from frame to frame (the fakes are recurrent), so equality above means something.
            Assert.IsFalse(ReplayTestData.Same(reference[10], reference[11]));
        }

        [Test]
        public void SteppingWalksTheFramesAndStopsAtTheEnds()
        {
            Session s = ReplayTestData.Walk(0.5);
            BodyPose[] reference = ReplayTestData.RunAll(Replay(s));
            SessionReplay r = Replay(s);
            Assert.IsFalse(r.StepBack(), "nothing before the first frame");
            for (int f = 0; f < r.FrameCount; f++)
            {
                Assert.IsTrue(r.Step());
                Assert.IsTrue(ReplayTestData.Same(reference[f], r.CurrentPose), "frame " + f);
            }
            Assert.IsTrue(r.IsAtEnd);
            Assert.IsFalse(r.Step(), "nothing after the last frame");
            Assert.AreEqual(r.FrameCount - 1, r.CurrentFrame);
            Assert.IsTrue(r.StepBack());
            Assert.IsTrue(ReplayTestData.Same(reference[r.FrameCount - 2], r.CurrentPose));
        }

        [Test]
        public void ACachedReplayRunsOnlyTheFramesItHasNotComputed()
        {
            Session s = ReplayTestData.Walk(2.0);
            SessionReplay r = Replay(s);
            r.Seek(60);
            Assert.AreEqual(61, r.CachedFrames);
            long ticks = r.Counters.ticks;
            r.Seek(5);
            r.Seek(60);
            Assert.AreEqual(ticks, r.Counters.ticks, "seeking back and forth within the cache runs no tick");
            r.RunRange(new FrameRange(30, 90));
            Assert.AreEqual(89, r.CurrentFrame);
            Assert.AreEqual(90, r.CachedFrames);
        }

        [Test]
        public void MetricsOverTheWholeSessionAreTheRunsFigures()
        {
            Session s = ReplayTestData.Walk(2.0);
            var acc = new MetricAccumulator();
            SessionReplay whole = Replay(s);
            whole.Run(new[] { acc });
            MetricResults expected = acc.Result();
            MetricResults range = Replay(s).Metrics(new FrameRange(0, s.FrameCount));
            Assert.Greater(expected.frames, 0);
            Assert.Greater(expected.jitterTerms, 0);
            Assert.AreEqual(expected.ToString(), range.ToString());
            Assert.AreEqual(expected.mpjpe, range.mpjpe);
            Assert.AreEqual(expected.mpjve, range.mpjve);
            Assert.AreEqual(expected.jitter, range.jitter);
            Assert.AreEqual(expected.frames, range.frames);
        }

        [Test]
        public void MetricsOfARangeAgainstATruthOffsetFromThePredictionHaveTheirClosedForm()
        {
            // The truth is the prediction moved by d on frames [a, b) and by d + v (f - a) / 60 beyond: MPJPE is
            // 100 |d| in cm over [a, b), MPJVE 0 there, and 100 |v| cm/s over a range past b.
            Session s = ReplayTestData.Walk(2.0);
            SessionReplay first = Replay(s);
            BodyPose[] pred = ReplayTestData.RunAll(first);
            var d = new Vec3(0.03f, -0.04f, 0f);            // 5 cm
            var v = new Vec3(0f, 0.06f, 0.08f);             // 10 cm/s
            int a = 20, b = 70, n = s.FrameCount;
            var joints = new Vec3[n * J];
            for (int f = 0; f < n; f++)
                for (int j = 0; j < J; j++)
                {
                    Vec3 offset = f < b ? d : d + v * ((f - b) / 60f);
                    joints[f * J + j] = pred[f].Position(j) - offset;
                }
            s.SetGroundTruth(s.frameTimes, s.rootPositions, joints, s.localRotations);
            SessionReplay r = Replay(s);
            MetricResults m = r.Metrics(new FrameRange(a, b));
            Assert.AreEqual(b - a, m.frames);
            Assert.AreEqual(5.0, m.mpjpe, 1e-4);
            Assert.AreEqual(5.0, m.hpe, 1e-4);
            Assert.AreEqual(5.0, m.rpe, 1e-4);
            Assert.AreEqual(0.0, m.mpjve, 1e-3);
            Assert.AreEqual((b - a - 1) * J, m.velocityTerms, "velocities start within the range");
            Assert.AreEqual((b - a - 3) * J, m.jitterTerms);
            MetricResults later = r.Metrics(new FrameRange(b + 5, n));
            Assert.AreEqual(10.0, later.mpjve, 1e-2);
        }

        [Test]
        public void TrackingLossEditsClearTheControllersFlagsOverTheirFramesOnly()
        {
            Session s = ReplayTestData.Walk(2.0);
            BodyPose[] reference = ReplayTestData.RunAll(Replay(s));
            SessionReplay r = Replay(s);
            r.Seek(100);
            r.TrackingLoss.Add(Device.LeftController, new FrameRange(40, 60));
            r.Seek(100);
            for (int f = 0; f <= 100; f++)
            {
                r.DevicePosition(f, Device.LeftController, out bool left);
                r.DevicePosition(f, Device.RightController, out bool right);
                Assert.IsTrue(right, "the right controller is untouched, frame " + f);
                // The last left sample delivered at frame f is dated near f or f + 1 (one tick of look-ahead).
                if (f >= 40 && f <= 58) Assert.IsFalse(left, "lost at frame " + f);
                if (f < 39 || f > 60) Assert.IsTrue(left, "tracked at frame " + f);
                Assert.AreEqual(!(f >= 40 && f < 60), r.ControllerTracked(Device.LeftController, f));
            }
            for (int f = 0; f < 39; f++) Assert.IsTrue(ReplayTestData.Same(reference[f], r.PoseAt(f)), "before the loss, frame " + f);
            Assert.IsFalse(ReplayTestData.Same(reference[50], r.PoseAt(50)), "the loss changes the body");
            r.TrackingLoss.Remove(Device.LeftController, new FrameRange(0, 200));
            r.Seek(100);
            for (int f = 0; f <= 100; f++) Assert.IsTrue(ReplayTestData.Same(reference[f], r.PoseAt(f)), "edit undone, frame " + f);
        }

        [Test]
        public void AnEvaluationMaskAndAnEditOverTheSameFramesGiveTheSameReplay()
        {
            Session s = ReplayTestData.Walk(1.5);
            SessionReplay masked = Replay(s);
            var left = new bool[masked.FrameCount];
            var right = new bool[masked.FrameCount];
            for (int f = 0; f < left.Length; f++) { left[f] = true; right[f] = !(f >= 10 && f < 30); }
            masked.SetEvaluationMask(left, right);
            SessionReplay edited = Replay(s);
            edited.TrackingLoss.Add(Device.RightController, new FrameRange(10, 30));
            BodyPose[] a = ReplayTestData.RunAll(masked), b = ReplayTestData.RunAll(edited);
            for (int f = 0; f < a.Length; f++) Assert.IsTrue(ReplayTestData.Same(a[f], b[f]), "frame " + f);
            Assert.AreEqual(masked.Metrics(new FrameRange(0, a.Length)).hpeMasked, edited.Metrics(new FrameRange(0, a.Length)).hpeMasked);
            Assert.Greater(edited.Metrics(new FrameRange(0, a.Length)).maskedHandTerms, 0, "HPE-masked counts the edited frames");
        }

        [Test]
        public void ChangingTheIkDropsTheCache()
        {
            Session s = ReplayTestData.Walk(1.0);
            SessionReplay r = Replay(s);
            r.Seek(40);
            Assert.AreEqual(41, r.CachedFrames);
            IkSettings ik = IkSettings.Default;
            r.SetIk(ik);
            Assert.AreEqual(0, r.CachedFrames);
        }

        [Test]
        public void ASessionWithoutHeadSamplesIsRefusedWithAMessage()
        {
            Session s = ReplayTestData.Walk(1.0, groundTruth: false, withHead: false);
            Assert.IsFalse(SessionReplay.TryCreate(s, ReplayTestData.Tracker(), 1, out SessionReplay replay, out string error));
            Assert.IsNull(replay);
            StringAssert.Contains("no head samples", error);
            // Constructed anyway, it has no frames and refuses every frame clearly.
            var empty = new SessionReplay(s, ReplayTestData.Tracker(), 1);
            Assert.AreEqual(0, empty.FrameCount);
            Assert.IsFalse(empty.Step());
            Assert.IsTrue(empty.IsAtEnd);
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => empty.Seek(0));
            StringAssert.Contains("no frames", e.Message);
            Assert.DoesNotThrow(() => empty.Run(new[] { new MetricAccumulator() }));
        }

        [Test]
        public void ASessionSpanningMoreThanSixHoursIsRefusedBeforeAnythingIsAllocated()
        {
            Session s = ReplayTestData.Walk(0.5, groundTruth: false);
            s.samples[s.samples.Length - 3].pose.timestamp = 1e6; // a corrupt head timestamp
            var e = Assert.Throws<SessionReplayException>(() => new SessionReplay(s, ReplayTestData.Tracker(), 1));
            StringAssert.Contains("head samples span", e.Message);
            Assert.IsFalse(SessionReplay.TryCreate(s, ReplayTestData.Tracker(), 1, out _, out string error));
            StringAssert.Contains("a timestamp is corrupt", error);
        }

        [Test]
        public void MetricsNeedTheGroundTruthAndFramesThatExist()
        {
            SessionReplay free = Replay(ReplayTestData.Walk(1.0, groundTruth: false));
            var e = Assert.Throws<SessionReplayException>(() => free.Metrics(new FrameRange(0, 10)));
            StringAssert.Contains("no ground truth", e.Message);
            SessionReplay r = Replay(ReplayTestData.Walk(1.0));
            Assert.Throws<SessionReplayException>(() => r.Metrics(new FrameRange(0, r.FrameCount + 1)));
            Assert.Throws<SessionReplayException>(() => Replay(ReplayTestData.Walk(1.0), cache: false).Metrics(new FrameRange(0, 5)));
        }

        [Test]
        public void ADamagedRecordingReplaysWhatTheReaderRecovered()
        {
            Session s = ReplayTestData.Walk(2.0);
            byte[] bytes = SessionWriter.ToBytes(s, samplesPerChunk: 64, framesPerChunk: 30);
            SessionReadResult clean = SessionReader.Read(bytes);
            SessionChunkInfo middle = clean.Chunks[clean.Chunks.Count / 2];
            bytes[(int)middle.Offset + SessionFormat.ChunkHeaderSize + 3] ^= 0x5A;
            SessionReadResult damaged = SessionReader.Read(bytes);
            Assert.IsFalse(damaged.IsClean);
            Assert.IsTrue(SessionReplay.TryCreate(damaged.Session, ReplayTestData.Tracker(), 1, out SessionReplay r, out string error), error);
            r.Seek(r.FrameCount - 1);
            Assert.IsTrue(r.CurrentPose.rootPosition.IsFinite);
        }
    }
}
