using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DeviceResamplerTests
    {
        static Vec3 LinearPosition(double t) => new Vec3((float)(0.5 + 1.2 * t), (float)(1.5 - 0.3 * t), (float)(-2 + 0.7 * t));
        static readonly Vec3 SpinAxis = Vec3.NormalizeOr(new Vec3(1, 2, -1), Vec3.UnitY);
        static Quat SteadyRotation(double t) => Quat.AxisAngle(SpinAxis, (float)(2.0 * t));

        static DevicePose At(double t, bool tracked = true) => new DevicePose(LinearPosition(t), SteadyRotation(t), tracked, t);

        [Test]
        public void InterpolatesLinearMotionAndSteadySpinExactly()
        {
            var r = new DeviceResampler();
            // 72 Hz with jitter: never on the 60 Hz grid.
            var rng = new Pcg32(3);
            double t = 0.001;
            while (t < 0.5) { r.Add(Device.LeftController, At(t)); t += 1 / 72.0 + 0.002 * (rng.NextDouble() - 0.5); }
            for (int k = 1; k < 29; k++)
            {
                double tick = k / 60.0;
                DevicePose p = r.Sample(Device.LeftController, tick);
                Assert.That(Vec3.Distance(p.position, LinearPosition(tick)), Is.LessThan(2e-6f), "tick " + k);
                // Slerp of a steady spin is exact; compare components (acos near 1 would hide 1e-4 rad errors).
                Quat e = SteadyRotation(tick);
                float sign = Quat.Dot(p.rotation, e) < 0 ? -1f : 1f;
                float err = MathF.Abs(p.rotation.x - sign * e.x) + MathF.Abs(p.rotation.y - sign * e.y)
                    + MathF.Abs(p.rotation.z - sign * e.z) + MathF.Abs(p.rotation.w - sign * e.w);
                Assert.That(err, Is.LessThan(2e-5f), "tick " + k);
                Assert.That(p.isTracked, Is.True);
                Assert.That(p.timestamp, Is.EqualTo(tick));
            }
        }

        [Test]
        public void SparseSamplesOfAFastSpinFollowTheGreatCircle()
        {
            // 5 Hz samples, 0.4 rad apart: a normalised lerp would be off by ~1e-4 in the quaternion between samples.
            var r = new DeviceResampler();
            for (int i = 0; i <= 5; i++) r.Add(Device.Head, At(0.2 * i));
            for (int k = 1; k < 60; k++)
            {
                double tick = k / 60.0;
                Quat p = r.Sample(Device.Head, tick).rotation, e = SteadyRotation(tick);
                float sign = Quat.Dot(p, e) < 0 ? -1f : 1f;
                float err = MathF.Abs(p.x - sign * e.x) + MathF.Abs(p.y - sign * e.y) + MathF.Abs(p.z - sign * e.z) + MathF.Abs(p.w - sign * e.w);
                Assert.That(err, Is.LessThan(2e-5f), "tick " + k);
            }
        }

        [Test]
        public void OutOfOrderArrivalGivesTheSameResultAsOrdered()
        {
            var ordered = new DeviceResampler();
            var shuffled = new DeviceResampler();
            double[] times = { 0.00, 0.013, 0.021, 0.034, 0.045, 0.052, 0.066, 0.08 };
            foreach (double t in times) ordered.Add(Device.Head, At(t));
            int[] order = { 1, 0, 3, 2, 5, 7, 4, 6 };
            foreach (int i in order) shuffled.Add(Device.Head, At(times[i]));
            Assert.That(shuffled.Count(Device.Head), Is.EqualTo(times.Length));
            for (int k = 0; k < 5; k++) // ticks inside the samples (0.0833 would hold the newest)
            {
                DevicePose a = ordered.Sample(Device.Head, k / 60.0), b = shuffled.Sample(Device.Head, k / 60.0);
                Assert.That(a.position, Is.EqualTo(b.position));
                Assert.That(a.rotation, Is.EqualTo(b.rotation));
                Assert.That(Vec3.Distance(a.position, LinearPosition(k / 60.0)), Is.LessThan(2e-6f));
            }
        }

        [Test]
        public void TickAfterNewestHoldsItAndBeforeOldestHoldsTheOldest()
        {
            var r = new DeviceResampler();
            r.Add(Device.RightController, At(0.10));
            r.Add(Device.RightController, At(0.12));
            Assert.That(r.Sample(Device.RightController, 0.5).position, Is.EqualTo(LinearPosition(0.12)));
            Assert.That(r.Sample(Device.RightController, 0.0).position, Is.EqualTo(LinearPosition(0.10)));
            Assert.That(r.Sample(Device.RightController, 0.12).position, Is.EqualTo(LinearPosition(0.12)));
        }

        [Test]
        public void TrackedOnlyIfBothBracketingSamplesAre()
        {
            var r = new DeviceResampler();
            r.Add(Device.LeftController, At(0.0));
            r.Add(Device.LeftController, At(0.02, tracked: false));
            r.Add(Device.LeftController, At(0.04));
            Assert.That(r.Sample(Device.LeftController, 0.01).isTracked, Is.False);
            Assert.That(r.Sample(Device.LeftController, 0.03).isTracked, Is.False);
            Assert.That(r.Sample(Device.LeftController, 0.0).isTracked, Is.True);
            Assert.That(r.Sample(Device.LeftController, 0.04).isTracked, Is.True);
        }

        [Test]
        public void DeviceWithoutSamplesIsUntrackedIdentity()
        {
            var r = new DeviceResampler();
            r.Add(Device.Head, At(0.0));
            DevicePose p = r.Sample(Device.RightController, 0.1);
            Assert.That(p.isTracked, Is.False);
            Assert.That(p.rotation, Is.EqualTo(Quat.Identity));
        }

        [Test]
        public void FullHistoryDropsTheOldestAndRejectsOlderSamples()
        {
            var r = new DeviceResampler(4);
            for (int i = 0; i < 10; i++) r.Add(Device.Head, At(i * 0.01));
            Assert.That(r.Count(Device.Head), Is.EqualTo(4));
            r.Add(Device.Head, At(0.001)); // older than everything kept
            Assert.That(r.Count(Device.Head), Is.EqualTo(4));
            Assert.That(r.Sample(Device.Head, 0.0).position, Is.EqualTo(LinearPosition(0.06)));
            Assert.That(r.NewestTime(Device.Head), Is.EqualTo(0.09));
            Assert.That(Vec3.Distance(r.Sample(Device.Head, 0.075).position, LinearPosition(0.075)), Is.LessThan(2e-6f));
            r.Add(Device.Head, At(0.075)); // fits inside: drops the oldest
            Assert.That(r.Sample(Device.Head, 0.06).position, Is.EqualTo(LinearPosition(0.07)));
        }

        [Test]
        public void BadSamplesAreSanitisedOrIgnored()
        {
            var r = new DeviceResampler();
            r.Add(Device.Head, new DevicePose(Vec3.Zero, Quat.Identity, true, double.NaN));
            Assert.That(r.Count(Device.Head), Is.EqualTo(0));
            r.Add(Device.Head, new DevicePose(new Vec3(float.NaN, 0, 0), new Quat(0, 0, 0, 0), true, 0.0));
            DevicePose p = r.Sample(Device.Head, 0.0);
            Assert.That(p.isTracked, Is.False);
            Assert.That(p.position.IsFinite && p.rotation.IsFinite, Is.True);
            Assert.That(p.rotation, Is.EqualTo(Quat.Identity));
        }

        [Test]
        public void TickClockCatchesUpWithoutDrift()
        {
            var clock = new TickClock(10.0);
            int ticks = 0;
            while (clock.TryAdvance(10.05, out _)) ticks++;
            Assert.That(ticks, Is.EqualTo(4)); // 10, 10+1/60, 10+2/60, 10+3/60
            clock.nextIndex = 60 * 3600;
            Assert.That(clock.NextTime, Is.EqualTo(10.0 + 3600.0));
        }

        [Test]
        public void AddingAndSamplingAllocateNothing()
        {
            var r = new DeviceResampler();
            var clock = new TickClock(0);
            var builder = new SignalBuilder();
            var cond = new float[ConditionLayout.Size];
            var body = new float[22];
            double t = 0;
            for (int i = 0; i < 100; i++) { r.Add(Device.Head, At(t)); t += 0.011; }
            AllocationMeter.AssertNoAllocation(500, i =>
            {
                r.Add(Device.Head, At(t));
                r.Add(Device.LeftController, At(t - 0.003));
                r.Add(Device.RightController, At(t + 0.001));
                t += 0.011;
                while (clock.TryAdvance(t, out double tick))
                {
                    r.SampleAll(tick, out var h, out var l, out var rr);
                    builder.Build(h, l, rr, body, cond, out _);
                }
            }, "DeviceResampler.Add + SampleAll + SignalBuilder.Build");
        }
    }
}
