using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class HeightCalibrationTests
    {
        /// <summary>
        /// Where the trainer's devices.py puts the HMD of a body standing on the floor with its head turned by
        /// <paramref name="head"/>: FK of the rest pose, toe joints on y = 0, eye offset scaled by height / 1.70.
        /// </summary>
        static DevicePose Hmd(in BodyShape shape, Quat head, Vec3 at, double t)
        {
            var local = new Quat[Skeleton.JointCount];
            for (int j = 0; j < local.Length; j++) local[j] = Quat.Identity;
            local[(int)Joint.Head] = head;
            float lift = -MathF.Min(shape.RestPosition(10).y, shape.RestPosition(11).y);
            var pose = new BodyPose();
            pose.SetFromLocal(shape, new Vec3(at.x, lift, at.z), local);
            Quat g = pose.GlobalRotation((int)Joint.Head);
            Vec3 p = pose.Position((int)Joint.Head) + g * (new Vec3(0f, 0.08f, 0.09f) * (shape.Height / 1.70f));
            return new DevicePose(p, g, true, t);
        }

        [Test]
        public void TheDefaultBodysHmdIsAtItsClosedFormHeight()
        {
            // Default body: head joint 1.60 m above the toe joints, height 1.70 m, HMD 8 cm above the head joint.
            Assert.AreEqual(1.70f, BodyShape.Default.Height, 1e-6f);
            DevicePose hmd = Hmd(BodyShape.Default, Quat.Identity, Vec3.Zero, 0);
            Assert.AreEqual(1.68f, hmd.position.y, 1e-6f);
            Assert.AreEqual(1.68f, HeightCalibration.EyeHeight(1.70f, Quat.Identity), 1e-6f);
            Assert.AreEqual(1.70f, HeightCalibration.HeightFromEye(1.68f, Quat.Identity), 1e-6f);
        }

        [Test]
        public void HeightFromEyeInvertsTheBodyModelAtAnyHeightAndTilt()
        {
            var rng = new Random(1);
            for (int i = 0; i < 100; i++)
            {
                float h = 1.0f + 1.3f * (float)rng.NextDouble();
                Quat head = MathTestUtil.RandomQuatWithin(rng, 0.4f);
                DevicePose hmd = Hmd(HeightCalibration.Scaled(h), head, Vec3.Zero, 0);
                Assert.AreEqual(hmd.position.y, HeightCalibration.EyeHeight(h, head), 2e-6f);
                Assert.AreEqual(h, HeightCalibration.HeightFromEye(hmd.position.y, hmd.rotation), 2e-6f);
            }
        }

        [Test]
        public void AnEnteredHeightScalesTheDefaultBody()
        {
            foreach (float h in new[] { 1.0f, 1.23f, 1.70f, 1.95f, 2.3f })
            {
                Assert.IsTrue(HeightCalibration.TryFromHeight(h, out BodyShape s, out string error), error);
                Assert.AreEqual(h, s.Height, 1e-5f);
                float f = (h - 0.10f) / 1.60f;
                for (int j = 1; j < Skeleton.JointCount; j++)
                    Assert.Less(Vec3.Distance(BodyShape.Default[j] * f, s[j]), 1e-6f, "joint " + j);
            }
        }

        [TestCase(0.99f, "1.0 to 2.3 m")]
        [TestCase(2.31f, "1.0 to 2.3 m")]
        [TestCase(-1f, "the entered height is -1.00 m")]
        [TestCase(float.NaN, "not a number")]
        [TestCase(float.PositiveInfinity, "not a number")]
        public void AnEnteredHeightOutsideTheRangeIsRefused(float h, string reason)
        {
            Assert.IsFalse(HeightCalibration.TryFromHeight(h, out BodyShape s, out string error));
            StringAssert.Contains(reason, error);
            Assert.AreEqual(BodyShape.Default.Height, s.Height, "the default body comes back");
        }

        static StandingHeightCalibrator Standing(in BodyShape shape, Quat head, int samples = 90, double rate = 72.0,
            Func<int, Vec3> wobble = null)
        {
            var c = new StandingHeightCalibrator();
            for (int i = 0; i < samples; i++)
            {
                DevicePose p = Hmd(shape, head, new Vec3(0.3f, 0f, -0.2f), 10.0 + i / rate);
                if (wobble != null) p.position += wobble(i);
                c.Add(p);
            }
            return c;
        }

        [Test]
        public void AStandingUserGivesTheirHeight()
        {
            var rng = new Random(2);
            for (int i = 0; i < 30; i++)
            {
                float h = 1.0f + 1.3f * (float)rng.NextDouble();
                Quat head = MathTestUtil.RandomQuatWithin(rng, 0.3f);
                StandingHeightCalibrator c = Standing(HeightCalibration.Scaled(h), head);
                Assert.IsTrue(c.TryCalibrate(out BodyShape s, out float measured, out string error), error);
                Assert.AreEqual(h, measured, 1e-4f);
                Assert.AreEqual(h, s.Height, 1e-4f);
            }
        }

        [Test]
        public void OutliersAreIgnored()
        {
            // Every seventh sample a tracking glitch 30 cm off, and small sway: the glitches do not move the result,
            // the sway averages out.
            StandingHeightCalibrator c = Standing(HeightCalibration.Scaled(1.62f), Quat.Identity, wobble: i =>
                new Vec3(0f, i % 7 == 3 ? 0.3f : 0.005f * MathF.Sin(i * 0.7f), 0f));
            Assert.IsTrue(c.TryCalibrate(out _, out float h, out string error), error);
            Assert.AreEqual(1.62f, h, 0.003f);
            // Without the outlier rule the glitches pull the average about 4 cm up: the rule is what holds it.
            c.OutlierTolerance = 10f;
            Assert.IsTrue(c.TryCalibrate(out _, out float plain, out error), error);
            Assert.Greater(plain - 1.62f, 0.03f);
        }

        [Test]
        public void AMovingUserIsRefused()
        {
            StandingHeightCalibrator bob = Standing(BodyShape.Default, Quat.Identity, wobble: i => new Vec3(0f, 0.1f * MathF.Sin(i * 0.2f), 0f));
            Assert.IsFalse(bob.TryCalibrate(out _, out float h, out string error));
            StringAssert.Contains("varied by more than 3 cm", error);
            Assert.IsNaN(h);
            StandingHeightCalibrator walk = Standing(BodyShape.Default, Quat.Identity, wobble: i => new Vec3(0.004f * i, 0f, 0f));
            Assert.IsFalse(walk.TryCalibrate(out _, out _, out error));
            StringAssert.Contains("moved", error);
            StandingHeightCalibrator look = Standing(BodyShape.Default, Rotation.FromAxisAngle(Vec3.UnitX, 0.7f));
            Assert.IsFalse(look.TryCalibrate(out _, out _, out error));
            StringAssert.Contains("tilted 40 degrees", error);
        }

        [Test]
        public void TooShortAWindowIsRefused()
        {
            Assert.IsFalse(new StandingHeightCalibrator().TryCalibrate(out _, out _, out string error));
            StringAssert.Contains("no tracked HMD sample", error);
            StandingHeightCalibrator c = Standing(BodyShape.Default, Quat.Identity, samples: 40); // 0.54 s at 72 Hz
            Assert.IsFalse(c.TryCalibrate(out _, out _, out error));
            StringAssert.Contains("stand still for 1.0 s", error);
            // Untracked samples do not count.
            var u = new StandingHeightCalibrator();
            for (int i = 0; i < 200; i++) u.Add(new DevicePose(new Vec3(0f, 1.68f, 0f), Quat.Identity, false, i / 72.0));
            Assert.AreEqual(0, u.Count);
        }

        [Test]
        public void HeightsOutsideTheRangeAreRefused()
        {
            // An HMD 0.9 m above the floor is a sitting user or a tracking origin at the eyes, not a 0.95 m adult.
            var c = new StandingHeightCalibrator();
            for (int i = 0; i < 90; i++) c.Add(new DevicePose(new Vec3(0f, 0.9f, 0f), Quat.Identity, true, i / 72.0));
            Assert.IsFalse(c.TryCalibrate(out _, out float h, out string error));
            StringAssert.Contains("the measured height is 0.96 m", error);
            StringAssert.Contains("standing", error);
            c.Clear();
            for (int i = 0; i < 90; i++) c.Add(new DevicePose(new Vec3(0f, 2.5f, 0f), Quat.Identity, true, i / 72.0));
            Assert.IsFalse(c.TryCalibrate(out _, out _, out error));
            StringAssert.Contains("1.0 to 2.3 m", error);
        }

        [Test]
        public void OnlyTheNewestWindowCounts()
        {
            // Seated first, then standing: the last second decides.
            var c = new StandingHeightCalibrator();
            for (int i = 0; i < 300; i++) c.Add(new DevicePose(new Vec3(0f, 1.2f, 0f), Quat.Identity, true, i / 72.0));
            for (int i = 300; i < 400; i++) c.Add(Hmd(HeightCalibration.Scaled(1.8f), Quat.Identity, Vec3.Zero, i / 72.0));
            Assert.IsTrue(c.TryCalibrate(out _, out float h, out string error), error);
            Assert.AreEqual(1.8f, h, 1e-4f);
        }

        [Test]
        public void CollectingAndCalibratingAllocateNothing()
        {
            var c = new StandingHeightCalibrator(256);
            DevicePose p = Hmd(BodyShape.Default, Quat.Identity, Vec3.Zero, 0);
            double t = 0;
            float sink = 0f;
            AllocationMeter.AssertNoAllocation(500, i =>
            {
                t += 1.0 / 90.0;
                p.timestamp = t;
                c.Add(p);
                if (i % 50 == 49 && c.TryCalibrate(out _, out float h, out _)) sink += h;
            }, "StandingHeightCalibrator");
            Assert.Greater(sink, 0f);
            Assert.AreEqual(256, c.Count, "the ring keeps the newest samples");
        }
    }
}
