using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class ReplayTimelineTests
    {
        [Test]
        public void PlayingAt1xShowsOneFramePerFrameInterval()
        {
            var t = new ReplayTimeline(100, 60);
            t.Play();
            for (int k = 1; k <= 50; k++) Assert.AreEqual(k, t.Advance(1.0 / 60.0), "k/60 summed in floats still lands on frame k");
            Assert.AreEqual(50.0 / 60.0, t.Time, 1e-9);
        }

        [Test]
        public void WithoutLoopingPlayStopsOnTheLastFrame()
        {
            var t = new ReplayTimeline(10, 60);
            t.Play();
            Assert.AreEqual(9, t.Advance(1.0));
            Assert.IsFalse(t.IsPlaying);
            Assert.AreEqual(9.0, t.Position);
            Assert.AreEqual(9, t.Advance(1.0), "a stopped timeline does not move");
            t.Play();
            Assert.AreEqual(0, t.Frame, "playing again from the end starts over");
            Assert.IsTrue(t.IsPlaying);
        }

        [Test]
        public void LoopingWrapsModuloTheFrameCount()
        {
            var t = new ReplayTimeline(10, 10) { Loop = true };
            t.Play();
            Assert.AreEqual(9, t.Advance(0.95));
            Assert.AreEqual(0, t.Advance(0.1), "frame 0 follows the last frame's interval");
            Assert.AreEqual(0.5, t.Position, 1e-9, "in frames");
            Assert.AreEqual(5, t.Advance(2.45), "two more periods and a half");
            Assert.IsTrue(t.IsPlaying);
        }

        [Test]
        public void ChangingSpeedWhilePlayingKeepsThePosition()
        {
            var t = new ReplayTimeline(1000, 60);
            t.Play();
            t.Advance(0.5);                  // 30 frames at 1x
            t.Speed = 2.0;
            t.Advance(0.5);                  // 60 more at 2x
            t.Speed = 0.1;
            t.Advance(1.0);                  // 6 more at 0.1x
            Assert.AreEqual(96.0, t.Position, 1e-9);
            Assert.AreEqual(96, t.Frame);
            t.Speed = 4.0;
            Assert.AreEqual(96 + 240, t.Advance(1.0));
        }

        [Test]
        public void SpeedsOutside0Point1To4AreRefusedAndTheSpeedKept(
            [Values(-1.0, -0.5, 0.0, 0.09, 4.01, double.NaN, double.PositiveInfinity)] double speed)
        {
            var t = new ReplayTimeline(10) { Speed = 1.5 };
            var e = Assert.Throws<ArgumentOutOfRangeException>(() => t.Speed = speed);
            StringAssert.Contains("0.1x to 4x", e.Message);
            Assert.AreEqual(1.5, t.Speed);
        }

        [Test]
        public void TheBoundarySpeedsAreAccepted()
        {
            var t = new ReplayTimeline(10);
            t.Speed = ReplayTimeline.MinSpeed;
            Assert.AreEqual(0.1, t.Speed);
            t.Speed = ReplayTimeline.MaxSpeed;
            Assert.AreEqual(4.0, t.Speed);
        }

        [Test]
        public void ScrubbingRoundsToTheNearestFrameAndClamps()
        {
            var t = new ReplayTimeline(11, 60); // frames 0..10: the slider's tenths
            Assert.AreEqual(0, t.Scrub(0.0));
            Assert.AreEqual(10, t.Scrub(1.0));
            Assert.AreEqual(3, t.Scrub(0.31));
            Assert.AreEqual(4, t.Scrub(0.35), "half a frame rounds up");
            Assert.AreEqual(3, t.Scrub(0.3499));
            Assert.AreEqual(0, t.Scrub(-2.0));
            Assert.AreEqual(10, t.Scrub(7.0));
            Assert.AreEqual(0, t.Scrub(double.NaN));
            for (int f = 0; f < 11; f++) Assert.AreEqual(f, t.FrameAtScrub(t.ScrubOf(f)), "a frame's slider value lands on it");
        }

        [Test]
        public void SteppingPausesAndClampsOrWraps()
        {
            var t = new ReplayTimeline(5);
            t.Play();
            Assert.AreEqual(1, t.StepFrames(1));
            Assert.IsFalse(t.IsPlaying);
            Assert.AreEqual(0, t.StepFrames(-3));
            Assert.AreEqual(4, t.StepFrames(100));
            t.Loop = true;
            Assert.AreEqual(0, t.StepFrames(1));
            Assert.AreEqual(4, t.StepFrames(-1));
            Assert.AreEqual(2, t.StepFrames(-12));
        }

        [Test]
        public void AZeroLengthTimelineShowsNoFrameAndNeverPlays()
        {
            var t = new ReplayTimeline(0);
            Assert.AreEqual(-1, t.Frame);
            t.Play();
            Assert.IsFalse(t.IsPlaying);
            Assert.AreEqual(-1, t.Advance(1.0));
            Assert.AreEqual(-1, t.Scrub(0.5));
            Assert.AreEqual(-1, t.StepFrames(1));
            Assert.AreEqual(-1, t.SetFrame(3));
            Assert.AreEqual(0.0, t.Duration);
        }

        [Test]
        public void AOneFrameTimelineStaysOnIt()
        {
            var t = new ReplayTimeline(1) { Loop = true };
            t.Play();
            Assert.AreEqual(0, t.Advance(3.7));
            Assert.AreEqual(0, t.Scrub(0.9));
            Assert.AreEqual(0, t.StepFrames(5));
            Assert.AreEqual(0.0, t.ScrubOf(0));
        }

        [Test]
        public void BadDeltasAndBadConstructionAreHandled()
        {
            var t = new ReplayTimeline(100);
            t.Play();
            t.Advance(0.5);
            double p = t.Position;
            Assert.AreEqual((int)p, t.Advance(-1.0), "time does not run backwards");
            Assert.AreEqual((int)p, t.Advance(double.NaN));
            Assert.AreEqual(p, t.Position);
            Assert.Throws<ArgumentOutOfRangeException>(() => new ReplayTimeline(-1));
            Assert.Throws<ArgumentOutOfRangeException>(() => new ReplayTimeline(10, 0));
            Assert.Throws<ArgumentOutOfRangeException>(() => new ReplayTimeline(10, double.NaN));
        }

        [Test]
        public void StopGoesBackToTheStart()
        {
            var t = new ReplayTimeline(100);
            t.Play();
            t.Advance(1.0);
            t.Stop();
            Assert.IsFalse(t.IsPlaying);
            Assert.AreEqual(0, t.Frame);
        }
    }
}
