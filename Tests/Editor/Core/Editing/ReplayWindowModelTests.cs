using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The replay window's state against replays run on their own (ReplayTestData's recurrent fakes, so a
    /// skipped frame, reset or edit shows in the poses).</summary>
    public class ReplayWindowModelTests
    {
        static SessionReplay NewReplay(Session s, IkSettings? ik = null)
        {
            var r = new SessionReplay(s, ReplayTestData.Tracker(), 7);
            if (ik.HasValue) r.SetIk(ik.Value);
            return r;
        }

        static void AssertSamePose(in BodyPose expected, in BodyPose actual, string what)
        {
            for (int j = 0; j < Skeleton.JointCount; j++)
                Assert.AreEqual(expected.Position(j), actual.Position(j), what + " joint " + j);
        }

        [Test]
        public void ASeekFarAheadIsComputedWithinTheBudgetPerUpdateAndEndsOnTheFramesPose()
        {
            Session s = ReplayTestData.Walk(2.0);
            var model = new ReplayWindowModel(NewReplay(s)) { FrameBudget = 8 };
            model.SetFrame(50);
            int updates = 0;
            while (model.IsCatchingUp)
            {
                int before = model.Replay.CachedFrames;
                model.Update(0.0);
                Assert.LessOrEqual(model.Replay.CachedFrames - before, 8, "one update computes at most the budget");
                Assert.Less(++updates, 100);
            }
            Assert.AreEqual(7, updates, "51 frames at 8 an update");
            Assert.AreEqual(50, model.ShownFrame);
            Assert.AreEqual(1f, model.CatchUpProgress);
            SessionReplay alone = NewReplay(s);
            alone.Seek(50);
            AssertSamePose(alone.CurrentPose, model.Replay.CurrentPose, "frame 50");
        }

        [Test]
        public void PlayingAdvancesByWallTimeTimesSpeedAndWaitsWhileFramesAreComputed()
        {
            Session s = ReplayTestData.Walk(2.0);
            var model = new ReplayWindowModel(NewReplay(s)) { FrameBudget = 1000 };
            model.Play();
            model.Update(1.0);
            Assert.AreEqual(0, model.ShownFrame, "the first update shows frame 0 before the playhead moves");
            model.Timeline.Speed = 2.0;
            Assert.IsTrue(model.Update(0.1));
            Assert.AreEqual(12, model.ShownFrame, "0.1 s at 2x and 60 frames/s");
            model.FrameBudget = 1;
            model.Update(0.1);
            Assert.AreEqual(13, model.ShownFrame, "one frame computed");
            Assert.AreEqual(24, model.TargetFrame);
            model.Update(1.0);
            Assert.AreEqual(24, model.TargetFrame, "the playhead waits for the computation");
            model.Pause();
            model.StepFrames(-3);
            model.FrameBudget = 1000;
            model.Update(0.0);
            Assert.AreEqual(21, model.ShownFrame);
        }

        [Test]
        public void SimulatedLossSwitchesTheControllerOffInBothReplaysOnlyOverItsFrames()
        {
            Session s = ReplayTestData.Walk(2.0);
            var model = new ReplayWindowModel(NewReplay(s), NewReplay(s, IkPresets.Get("Stiff legs")));
            model.SimulateLoss(Device.LeftController, new FrameRange(20, 40));
            foreach (SessionReplay r in new[] { model.Replay, model.Comparison })
                for (int f = 0; f < model.FrameCount; f++)
                {
                    Assert.AreEqual(f < 20 || f >= 40, r.ControllerTracked(Device.LeftController, f), "left at " + f);
                    Assert.IsTrue(r.ControllerTracked(Device.RightController, f), "right at " + f);
                }
            model.SetFrame(60);
            model.Complete();
            SessionReplay alone = NewReplay(s);
            alone.TrackingLoss.Add(Device.LeftController, new FrameRange(20, 40));
            alone.Seek(60);
            AssertSamePose(alone.CurrentPose, model.Replay.CurrentPose, "with the loss");

            model.ClearSimulatedLoss();
            Assert.IsTrue(model.Comparison.ControllerTracked(Device.LeftController, 30));
            Assert.Throws<ArgumentException>(() => model.SimulateLoss(Device.Head, new FrameRange(0, 5)));
            int n = model.FrameCount;
            model.SimulateLoss(Device.RightController, new FrameRange(n - 3, n + 10));
            Assert.IsFalse(model.Replay.ControllerTracked(Device.RightController, n - 1), "clamped to the session");
            Assert.IsTrue(model.Replay.ControllerTracked(Device.RightController, n - 4));
        }

        [Test]
        public void AfterAnIkChangeOrAnEditTheShownFrameIsComputedAgainWithinTheBudget()
        {
            Session s = ReplayTestData.Walk(2.0);
            var model = new ReplayWindowModel(NewReplay(s), NewReplay(s)) { FrameBudget = 8 };
            model.SetFrame(30);
            while (model.IsCatchingUp) model.Update(0.0);
            model.SimulateLoss(Device.LeftController, new FrameRange(5, 25));
            Assert.IsTrue(model.IsCatchingUp, "the shown pose is from before the edit");
            int updates = 0;
            while (model.IsCatchingUp) { model.Update(0.0); Assert.Less(++updates, 100); }
            Assert.AreEqual(4, updates, "31 frames again at 8 an update");
            SessionReplay alone = NewReplay(s);
            alone.TrackingLoss.Add(Device.LeftController, new FrameRange(5, 25));
            alone.Seek(30);
            AssertSamePose(alone.CurrentPose, model.Replay.CurrentPose, "avatar after the edit");
            AssertSamePose(alone.CurrentPose, model.Comparison.CurrentPose, "comparison after the edit");

            IkSettings seated = IkPresets.Get("Seated");
            model.SetIk(seated);
            Assert.IsTrue(model.IsCatchingUp, "the shown pose is from before the IK change");
            while (model.IsCatchingUp) model.Update(0.0);
            SessionReplay withIk = NewReplay(s, seated);
            withIk.TrackingLoss.Add(Device.LeftController, new FrameRange(5, 25));
            withIk.Seek(30);
            AssertSamePose(withIk.CurrentPose, model.Replay.CurrentPose, "avatar after the IK change");
        }

        [Test]
        public void TheMarkedRangeIsOrderedAndClampedAndDefaultsToTheWholeSession()
        {
            var model = new ReplayWindowModel(NewReplay(ReplayTestData.Walk(1.0)));
            Assert.AreEqual(new FrameRange(0, model.FrameCount), model.PlayedRange);
            model.MarkRange(30, 10);
            Assert.AreEqual(new FrameRange(10, 31), model.PlayedRange);
            model.MarkRange(-5, 1000);
            Assert.AreEqual(new FrameRange(0, model.FrameCount), model.PlayedRange);
            model.ClearRange();
            model.MarkIn(12);
            Assert.AreEqual(new FrameRange(12, model.FrameCount), model.PlayedRange);
            model.MarkOut(20);
            Assert.AreEqual(new FrameRange(12, 21), model.PlayedRange);
        }

        [Test]
        public void MetricsAreTheRangesOwnAndFollowRangeEditsAndSettings()
        {
            Session s = ReplayTestData.Walk(2.0);
            var model = new ReplayWindowModel(NewReplay(s), NewReplay(s, IkPresets.Get("Stiff legs")));
            model.MarkRange(10, 59);
            Assert.IsTrue(model.TryGetMetrics(out MetricResults m, out MetricResults? c, out string error), error);
            Assert.AreEqual(NewReplay(s).Metrics(new FrameRange(10, 60)).mpjpe, m.mpjpe);
            Assert.IsTrue(c.HasValue);
            Assert.AreEqual(NewReplay(s, IkPresets.Get("Stiff legs")).Metrics(new FrameRange(10, 60)).mpjpe, c.Value.mpjpe);
            Assert.AreEqual(50, m.frames);

            model.SimulateLoss(Device.LeftController, new FrameRange(0, 120));
            Assert.IsTrue(model.TryGetMetrics(out MetricResults lost, out _, out _));
            SessionReplay alone = NewReplay(s);
            alone.TrackingLoss.Add(Device.LeftController, new FrameRange(0, 120));
            Assert.AreEqual(alone.Metrics(new FrameRange(10, 60)).hpeMasked, lost.hpeMasked);
            Assert.AreNotEqual(m.hpeMasked, lost.hpeMasked);

            model.ClearSimulatedLoss();
            model.SetIk(IkPresets.Get("Seated"));
            Assert.IsTrue(model.TryGetMetrics(out MetricResults seated, out _, out _));
            Assert.AreEqual(NewReplay(s, IkPresets.Get("Seated")).Metrics(new FrameRange(10, 60)).mpjpe, seated.mpjpe);
        }

        [Test]
        public void WithoutGroundTruthThereIsNoGhostAndMetricsSayWhy()
        {
            var model = new ReplayWindowModel(NewReplay(ReplayTestData.Walk(1.0, groundTruth: false)));
            Assert.IsFalse(model.ShowGroundTruth);
            Assert.AreEqual(0, model.GroundTruthJoints(0).Length);
            Assert.IsFalse(model.TryGetMetrics(out _, out MetricResults? c, out string error));
            Assert.IsFalse(c.HasValue);
            StringAssert.Contains("no ground truth", error);
        }

        [Test]
        public void AComparisonOfAnotherSessionIsRefused()
        {
            SessionReplay a = NewReplay(ReplayTestData.Walk(1.0)), b = NewReplay(ReplayTestData.Walk(2.0));
            Assert.Throws<ArgumentException>(() => new ReplayWindowModel(a, b));
            var model = new ReplayWindowModel(a);
            Assert.Throws<ArgumentException>(() => model.SetComparison(b));
            Assert.IsNull(model.Comparison);
        }
    }
}
