using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DeviceGathererTests
    {
        static readonly Quat Turn = Quat.NormalizeSafe(new Quat(0.1f, 0.3f, -0.2f, 0.9f));
        static readonly Quat Turn2 = Quat.NormalizeSafe(new Quat(-0.4f, 0.1f, 0.2f, 0.8f));

        static DeviceReading Tracked(Vec3 p, Quat q, double t) => new DeviceReading
        {
            connected = true, isTracked = true, trackingState = DeviceTrackingFlags.PositionAndRotation,
            position = p, rotation = q, timestamp = t,
        };

        static DeviceReading With(DeviceReading r, bool? isTracked = null, DeviceTrackingFlags? flags = null,
            Vec3? p = null, Quat? q = null)
        {
            if (isTracked.HasValue) r.isTracked = isTracked.Value;
            if (flags.HasValue) r.trackingState = flags.Value;
            if (p.HasValue) r.position = p.Value;
            if (q.HasValue) r.rotation = q.Value;
            return r;
        }

        /// <summary>Gathers one frame where only the left controller reads <paramref name="left"/> (others disconnected).</summary>
        static bool GatherLeft(ref DeviceGatherer g, DeviceReading left, out DevicePose sample)
        {
            var readings = new[] { DeviceReading.Disconnected(left.timestamp), left, DeviceReading.Disconnected(left.timestamp) };
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            g.Gather(readings, samples, fresh);
            Assert.IsFalse(fresh[0]); Assert.IsFalse(fresh[2]);
            sample = samples[1];
            return fresh[1];
        }

        static void AssertPose(DevicePose s, Vec3 p, Quat q, bool tracked, double t)
        {
            Assert.AreEqual(p, s.position, "position");
            Assert.Less(MathTestUtil.QuatDistance(q, s.rotation), 1e-6f, "rotation " + s.rotation + " vs " + q);
            Assert.AreEqual(tracked, s.isTracked, "isTracked");
            Assert.AreEqual(t, s.timestamp, "timestamp");
        }

        [Test]
        public void ATrackedReadingPassesThrough()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            Assert.IsTrue(GatherLeft(ref g, Tracked(p, Turn, 1.0), out DevicePose s));
            AssertPose(s, p, Turn, true, 1.0);
            Assert.IsTrue(g.HasFed(Device.LeftController));
            Assert.AreEqual(1.0, g.LastTimestamp(Device.LeftController));
            Assert.IsFalse(g.HasFed(Device.Head));
        }

        [Test]
        public void PositionNeedsBothThePositionFlagAndIsTracked()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            var elsewhere = new Vec3(5f, 5f, 5f);
            // Before any valid position: untracked at the origin.
            GatherLeft(ref g, With(Tracked(elsewhere, Turn, 0.5), isTracked: false), out DevicePose s);
            AssertPose(s, Vec3.Zero, Turn, false, 0.5);
            GatherLeft(ref g, Tracked(p, Turn, 1.0), out s);
            AssertPose(s, p, Turn, true, 1.0);
            // isTracked false: held at the last valid position.
            GatherLeft(ref g, With(Tracked(elsewhere, Turn, 1.1), isTracked: false), out s);
            AssertPose(s, p, Turn, false, 1.1);
            // Position flag missing: the same.
            GatherLeft(ref g, With(Tracked(elsewhere, Turn, 1.2), flags: DeviceTrackingFlags.Rotation), out s);
            AssertPose(s, p, Turn, false, 1.2);
        }

        [Test]
        public void RotationNeedsTheRotationFlag()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            // Before any valid rotation: identity.
            GatherLeft(ref g, With(Tracked(p, Turn2, 1.0), flags: DeviceTrackingFlags.Position), out DevicePose s);
            AssertPose(s, p, Quat.Identity, true, 1.0);
            GatherLeft(ref g, Tracked(p, Turn, 1.1), out s);
            AssertPose(s, p, Turn, true, 1.1);
            GatherLeft(ref g, With(Tracked(p, Turn2, 1.2), flags: DeviceTrackingFlags.Position), out s);
            AssertPose(s, p, Turn, true, 1.2);
            // The rotation stays valid without a valid position (controllers keep their IMU).
            GatherLeft(ref g, With(Tracked(p, Turn2, 1.3), isTracked: false), out s);
            AssertPose(s, p, Turn2, false, 1.3);
        }

        [Test]
        public void NonFiniteAndZeroValuesAreInvalid()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            GatherLeft(ref g, Tracked(p, Turn, 1.0), out DevicePose s);
            double t = 1.0;
            foreach (Vec3 bad in new[] { new Vec3(float.NaN, 1f, 0f), new Vec3(0f, float.PositiveInfinity, 0f), Vec3.Zero })
            {
                t += 0.01;
                GatherLeft(ref g, Tracked(bad, Turn, t), out s);
                AssertPose(s, p, Turn, false, t);
            }
            foreach (Quat bad in new[] { new Quat(float.NaN, 0f, 0f, 1f), new Quat(0f, 0f, 0f, 0f), new Quat(0f, float.NegativeInfinity, 0f, 1f), new Quat(1e-30f, 0f, 0f, 0f) })
            {
                t += 0.01;
                GatherLeft(ref g, Tracked(p, bad, t), out s);
                AssertPose(s, p, Turn, true, t);
            }
            // A valid but unnormalised rotation is normalised.
            t += 0.01;
            GatherLeft(ref g, Tracked(p, new Quat(0f, 0f, 0f, 3f), t), out s);
            Assert.AreEqual(Quat.Identity, s.rotation);
        }

        [Test]
        public void ATimestampThatDoesNotAdvanceIsNeverFedAgain()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            Assert.IsTrue(GatherLeft(ref g, Tracked(p, Turn, 2.0), out _));
            // The same reading again in the same frame (a source read twice), an equal time with another value,
            // an older time, a NaN or infinite time: nothing new.
            Assert.IsFalse(GatherLeft(ref g, Tracked(p, Turn, 2.0), out _));
            Assert.IsFalse(GatherLeft(ref g, Tracked(new Vec3(1f, 1f, 1f), Turn2, 2.0), out _));
            Assert.IsFalse(GatherLeft(ref g, Tracked(p, Turn, 1.9), out _));
            Assert.IsFalse(GatherLeft(ref g, Tracked(p, Turn, double.NaN), out _));
            Assert.IsFalse(GatherLeft(ref g, Tracked(p, Turn, double.PositiveInfinity), out _));
            // The rejected readings changed nothing: an untracked sample still holds the first position.
            Assert.IsTrue(GatherLeft(ref g, With(Tracked(p * 3f, Turn, 2.1), isTracked: false, flags: DeviceTrackingFlags.None), out DevicePose s));
            AssertPose(s, p, Turn, false, 2.1);
            Assert.AreEqual(2.1, g.LastTimestamp(Device.LeftController));
        }

        [Test]
        public void ADisconnectYieldsOneUntrackedSampleThenNothing()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            GatherLeft(ref g, Tracked(p, Turn, 1.0), out _);
            Assert.IsTrue(GatherLeft(ref g, DeviceReading.Disconnected(1.1), out DevicePose s));
            AssertPose(s, p, Turn, false, 1.1);
            Assert.IsFalse(GatherLeft(ref g, DeviceReading.Disconnected(1.2), out _));
            Assert.IsFalse(GatherLeft(ref g, DeviceReading.Disconnected(1.3), out _));
        }

        [Test]
        public void ADisconnectWhoseTimeDoesNotAdvanceIsReportedAtTheNextTime()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            GatherLeft(ref g, Tracked(p, Turn, 1.0), out _);
            Assert.IsFalse(GatherLeft(ref g, DeviceReading.Disconnected(1.0), out _));
            Assert.IsTrue(GatherLeft(ref g, DeviceReading.Disconnected(1.05), out DevicePose s));
            AssertPose(s, p, Turn, false, 1.05);
            Assert.IsFalse(GatherLeft(ref g, DeviceReading.Disconnected(1.1), out _));
        }

        [Test]
        public void ANeverConnectedDeviceYieldsNothing()
        {
            var g = DeviceGatherer.Create();
            for (int i = 0; i < 3; i++) Assert.IsFalse(GatherLeft(ref g, DeviceReading.Disconnected(i), out _));
        }

        [Test]
        public void AReconnectStartsClean()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            GatherLeft(ref g, Tracked(p, Turn, 1.0), out _);
            GatherLeft(ref g, DeviceReading.Disconnected(1.1), out _);
            // Reconnected, not yet tracked, no rotation: nothing from before the disconnect is held.
            Assert.IsTrue(GatherLeft(ref g, With(Tracked(p * 2f, Turn2, 2.0), isTracked: false, flags: DeviceTrackingFlags.None), out DevicePose s));
            AssertPose(s, Vec3.Zero, Quat.Identity, false, 2.0);
            // The timestamp rule carries across the reconnect.
            Assert.IsFalse(GatherLeft(ref g, Tracked(p, Turn, 1.05), out _));
            Assert.IsTrue(GatherLeft(ref g, Tracked(p * 2f, Turn2, 2.1), out s));
            AssertPose(s, p * 2f, Turn2, true, 2.1);
        }

        [Test]
        public void AnUntrackedHeadIsFedUntrackedAndHeld()
        {
            var g = DeviceGatherer.Create();
            var head = new Vec3(0f, 1.6f, 0f);
            var readings = new[] { Tracked(head, Turn, 1.0), DeviceReading.Disconnected(1.0), DeviceReading.Disconnected(1.0) };
            var samples = new DevicePose[3]; var fresh = new bool[3];
            g.Gather(readings, samples, fresh);
            Assert.IsTrue(fresh[0]);
            // Headset taken off: the source reports the head untracked; the pose is held, the sample still fed.
            readings[0] = With(Tracked(new Vec3(3f, 0.5f, 3f), Turn2, 1.1), isTracked: false);
            g.Gather(readings, samples, fresh);
            Assert.IsTrue(fresh[0]);
            AssertPose(samples[0], head, Turn2, false, 1.1);
        }

        [Test]
        public void DevicesAreIndependentAndStaleOnesKeepTheirSample()
        {
            var g = DeviceGatherer.Create();
            var readings = new[] { Tracked(new Vec3(0f, 1.6f, 0f), Turn, 1.0), Tracked(new Vec3(-0.3f, 1f, 0.2f), Turn, 1.0), Tracked(new Vec3(0.3f, 1f, 0.2f), Turn2, 1.0) };
            var samples = new DevicePose[3]; var fresh = new bool[3];
            g.Gather(readings, samples, fresh);
            Assert.AreEqual(new[] { true, true, true }, fresh);
            readings[0].timestamp = 1.1; readings[2].timestamp = 1.1;
            samples[1] = DevicePose.Missing(-7);
            g.Gather(readings, samples, fresh);
            Assert.AreEqual(new[] { true, false, true }, fresh);
            Assert.AreEqual(-7.0, samples[1].timestamp, "a stale device's sample is left as it was");
            AssertPose(samples[2], new Vec3(0.3f, 1f, 0.2f), Turn2, true, 1.1);
        }

        [Test]
        public void ResetForgetsEverything()
        {
            var g = DeviceGatherer.Create();
            var p = new Vec3(0.2f, 1.1f, 0.3f);
            GatherLeft(ref g, Tracked(p, Turn, 5.0), out _);
            g.Reset();
            Assert.IsFalse(g.HasFed(Device.LeftController));
            Assert.IsNaN(g.LastTimestamp(Device.LeftController));
            Assert.IsTrue(GatherLeft(ref g, With(Tracked(p, Turn, 1.0), isTracked: false, flags: DeviceTrackingFlags.None), out DevicePose s));
            AssertPose(s, Vec3.Zero, Quat.Identity, false, 1.0);
        }

        [Test]
        public void ShortSpansNeverThrow()
        {
            var g = DeviceGatherer.Create();
            var readings = new[] { Tracked(new Vec3(0f, 1.6f, 0f), Turn, 1.0), Tracked(new Vec3(0.1f, 1f, 0f), Turn, 1.0) };
            var samples = new DevicePose[3]; var fresh = new bool[] { true, true, true };
            g.Gather(readings, samples, fresh);
            Assert.AreEqual(new[] { true, true, false }, fresh);
            g.Gather(ReadOnlySpan<DeviceReading>.Empty, samples, fresh);
            Assert.AreEqual(new[] { false, false, false }, fresh);
            g.Gather(readings, Span<DevicePose>.Empty, Span<bool>.Empty);
        }

        [Test]
        public void GatherAllocatesNothing()
        {
            var g = DeviceGatherer.Create();
            var readings = new[] { Tracked(new Vec3(0f, 1.6f, 0f), Turn, 0), Tracked(new Vec3(-0.3f, 1f, 0.2f), Turn, 0), DeviceReading.Disconnected(0) };
            var samples = new DevicePose[3]; var fresh = new bool[3];
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                for (int d = 0; d < 3; d++) readings[d].timestamp += 0.01;
                readings[1].connected = i % 7 != 0;
                g.Gather(readings, samples, fresh);
            }, "DeviceGatherer.Gather");
        }

        [Test]
        public void IsBlittable()
        {
            // Burst and NativeArray need an unmanaged struct: no reference fields anywhere inside.
            Assert.IsTrue(IsUnmanaged<DeviceGatherer>());
        }

        static bool IsUnmanaged<T>() where T : unmanaged => true;
    }
}
