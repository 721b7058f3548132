using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class TrackingLossEditsTests
    {
        static FrameRange R(int a, int b) => new FrameRange(a, b);

        [Test]
        public void OverlappingAndTouchingRangesMerge()
        {
            var e = new TrackingLossEdits();
            e.Add(Device.LeftController, R(10, 20));
            e.Add(Device.LeftController, R(30, 40));
            e.Add(Device.LeftController, R(0, 5));
            CollectionAssert.AreEqual(new[] { R(0, 5), R(10, 20), R(30, 40) }, e.RangesOf(Device.LeftController));
            e.Add(Device.LeftController, R(15, 32));
            CollectionAssert.AreEqual(new[] { R(0, 5), R(10, 40) }, e.RangesOf(Device.LeftController));
            e.Add(Device.LeftController, R(5, 10));
            CollectionAssert.AreEqual(new[] { R(0, 40) }, e.RangesOf(Device.LeftController), "touching ranges merge");
            CollectionAssert.IsEmpty(e.RangesOf(Device.RightController), "the other controller is untouched");
        }

        [Test]
        public void RemovingCutsRanges()
        {
            var e = new TrackingLossEdits();
            e.Add(Device.RightController, R(0, 100));
            e.Remove(Device.RightController, R(40, 60));
            CollectionAssert.AreEqual(new[] { R(0, 40), R(60, 100) }, e.RangesOf(Device.RightController));
            e.Remove(Device.RightController, R(90, 200));
            e.Remove(Device.RightController, R(0, 1));
            CollectionAssert.AreEqual(new[] { R(1, 40), R(60, 90) }, e.RangesOf(Device.RightController));
        }

        [Test]
        public void RandomEditsAgreeWithAFrameByFrameModel()
        {
            var rng = new Random(5);
            var e = new TrackingLossEdits();
            var model = new bool[2, 300];
            for (int step = 0; step < 2000; step++)
            {
                int c = rng.Next(2);
                Device d = c == 0 ? Device.LeftController : Device.RightController;
                int a = rng.Next(290), b = a + 1 + rng.Next(Math.Min(40, 300 - a - 1) + 1);
                b = Math.Min(b, 300);
                bool add = rng.Next(3) > 0;
                int before = e.Version;
                bool changes = false;
                for (int f = a; f < b; f++) changes |= model[c, f] != add;
                if (add) e.Add(d, R(a, b)); else e.Remove(d, R(a, b));
                for (int f = a; f < b; f++) model[c, f] = add;
                Assert.AreEqual(changes, e.Version != before, "the version moves exactly when something changed");
                IReadOnlyList<FrameRange> ranges = e.RangesOf(d);
                for (int i = 1; i < ranges.Count; i++) Assert.Less(ranges[i - 1].End, ranges[i].Start, "sorted, disjoint, not touching");
            }
            var tracked = new bool[300];
            for (int c = 0; c < 2; c++)
            {
                Device d = c == 0 ? Device.LeftController : Device.RightController;
                for (int f = 0; f < 300; f++) tracked[f] = true;
                e.ApplyTo(d, tracked);
                for (int f = 0; f < 300; f++)
                {
                    Assert.AreEqual(model[c, f], e.IsLost(d, f), $"{d} frame {f}");
                    Assert.AreEqual(!model[c, f], tracked[f]);
                }
            }
        }

        [Test]
        public void TheHeadCannotBeSwitchedOff()
        {
            var e = new TrackingLossEdits();
            var ex = Assert.Throws<ArgumentException>(() => e.Add(Device.Head, R(0, 10)));
            StringAssert.Contains("controller", ex.Message);
            Assert.IsFalse(e.IsLost(Device.Head, 3));
        }

        [Test]
        public void EmptyOrReversedRangesAreRefused()
        {
            Assert.Throws<ArgumentException>(() => new FrameRange(5, 5));
            Assert.Throws<ArgumentException>(() => new FrameRange(5, 2));
            Assert.Throws<ArgumentOutOfRangeException>(() => new FrameRange(-1, 2));
            Assert.AreEqual(R(3, 8), FrameRange.Inclusive(3, 7));
        }

        [Test]
        public void ClearingBumpsTheVersionOnlyWhenSomethingGoes()
        {
            var e = new TrackingLossEdits();
            e.Clear();
            Assert.AreEqual(0, e.Version);
            e.Add(Device.LeftController, R(0, 3));
            e.Add(Device.LeftController, R(0, 3));
            Assert.AreEqual(1, e.Version, "adding what is already lost changes nothing");
            e.Clear();
            Assert.AreEqual(2, e.Version);
            Assert.AreEqual(0, e.Count);
        }
    }
}
