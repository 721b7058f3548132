using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class XRReadingsTests
    {
        // UnityEngine.XR.InputTrackingState: None 0, Position 1, Rotation 2, Velocity 4, AngularVelocity 8,
        // Acceleration 16, AngularAcceleration 32, All 63 (Unity's Script Reference).
        [TestCase(0, DeviceTrackingFlags.None)]
        [TestCase(1, DeviceTrackingFlags.Position)]
        [TestCase(2, DeviceTrackingFlags.Rotation)]
        [TestCase(3, DeviceTrackingFlags.PositionAndRotation)]
        [TestCase(63, DeviceTrackingFlags.PositionAndRotation)]
        [TestCase(4 | 8 | 16 | 32, DeviceTrackingFlags.None)]
        [TestCase(2 | 4, DeviceTrackingFlags.Rotation)]
        [TestCase(-1, DeviceTrackingFlags.PositionAndRotation)]
        public void TrackingStateKeepsOnlyThePoseBits(int state, DeviceTrackingFlags expected)
        {
            Assert.That(XRTrackingState.ToFlags(state), Is.EqualTo(expected));
        }

        [Test]
        public void AConnectedDeviceReportsWhatItsRuntimeSaid()
        {
            var p = new Vec3(0.1f, 1.2f, -0.3f);
            var q = Quat.NormalizeSafe(new Quat(0.1f, 0.2f, 0.3f, 0.9f));
            DeviceReading r = XRReadings.Device(true, true, 3, p, q, 12.5);
            Assert.That(r.connected, Is.True);
            Assert.That(r.isTracked, Is.True);
            Assert.That(r.trackingState, Is.EqualTo(DeviceTrackingFlags.PositionAndRotation));
            Assert.That(r.position, Is.EqualTo(p));
            Assert.That(r.rotation, Is.EqualTo(q));
            Assert.That(r.timestamp, Is.EqualTo(12.5));
        }

        [Test]
        public void AnUntrackedControllerKeepsItsRotationFlagAndPose()
        {
            // Out of the headset's view: OpenXR keeps the IMU rotation, drops position and isTracked.
            var q = Quat.NormalizeSafe(new Quat(0f, 0.7f, 0f, 0.7f));
            DeviceReading r = XRReadings.Device(true, false, 2, new Vec3(1, 2, 3), q, 1.0);
            Assert.That(r.isTracked, Is.False);
            Assert.That(r.trackingState, Is.EqualTo(DeviceTrackingFlags.Rotation));
            Assert.That(r.rotation, Is.EqualTo(q));
        }

        [Test]
        public void ADisconnectedDeviceReportsNothing()
        {
            DeviceReading r = XRReadings.Device(false, true, 3, new Vec3(1, 2, 3), new Quat(0f, 1f, 0f, 0f), 4.0);
            Assert.That(r.connected, Is.False);
            Assert.That(r.isTracked, Is.False);
            Assert.That(r.trackingState, Is.EqualTo(DeviceTrackingFlags.None));
            Assert.That(r.position, Is.EqualTo(Vec3.Zero));
            Assert.That(r.rotation, Is.EqualTo(Quat.Identity));
            Assert.That(r.timestamp, Is.EqualTo(4.0));
        }

        [Test]
        public void AHeadsetTakenOffReadsAsAnUntrackedHead()
        {
            var p = new Vec3(0f, 1.6f, 0f);
            DeviceReading on = XRReadings.Head(true, true, 3, true, p, Quat.Identity, 2.0);
            DeviceReading off = XRReadings.Head(true, true, 3, false, p, Quat.Identity, 2.0);
            Assert.That(on.isTracked, Is.True);
            Assert.That(on.trackingState, Is.EqualTo(DeviceTrackingFlags.PositionAndRotation));
            Assert.That(off.connected, Is.True, "still there, just not on a head");
            Assert.That(off.isTracked, Is.False);
            Assert.That(off.trackingState, Is.EqualTo(DeviceTrackingFlags.None));
            Assert.That(off.position, Is.EqualTo(p));
            Assert.That(XRReadings.Head(false, true, 3, true, p, Quat.Identity, 2.0).connected, Is.False);
        }

        [Test]
        public void TimestampIsTheDevicesLastUpdateOrNowBeforeAnyUpdate()
        {
            Assert.That(XRReadings.Timestamp(3.25, 4.0), Is.EqualTo(3.25));
            Assert.That(XRReadings.Timestamp(0.0, 4.0), Is.EqualTo(4.0));
            Assert.That(XRReadings.Timestamp(double.NaN, 4.0), Is.EqualTo(4.0));
            Assert.That(XRReadings.Timestamp(double.PositiveInfinity, 4.0), Is.EqualTo(4.0));
            Assert.That(XRReadings.Timestamp(-1.0, 4.0), Is.EqualTo(4.0));
        }
    }

    public class XRControllerRolesTests
    {
        static XRControllerCandidate C(XRHandUsage u, bool tracked, double t) => new XRControllerCandidate(u, tracked, t);

        [Test]
        public void EachHandGoesToTheControllerWithItsUsage()
        {
            ReadOnlySpan<XRControllerCandidate> c = new[] { C(XRHandUsage.Right, true, 1), C(XRHandUsage.Left, true, 1) };
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Left), Is.EqualTo(1));
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Right), Is.EqualTo(0));
        }

        [Test]
        public void SwappedUsagesSwapTheRolesOnTheNextFrame()
        {
            var c = new[] { C(XRHandUsage.Left, true, 1), C(XRHandUsage.Right, true, 1) };
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Left), Is.EqualTo(0));
            c[0].usage = XRHandUsage.Right;
            c[1].usage = XRHandUsage.Left;
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Left), Is.EqualTo(1));
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Right), Is.EqualTo(0));
        }

        [Test]
        public void AMissingHandOrAControllerWithoutUsageGivesNone()
        {
            ReadOnlySpan<XRControllerCandidate> c = new[] { C(XRHandUsage.None, true, 5), C(XRHandUsage.Right, true, 1) };
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.Left), Is.EqualTo(-1));
            Assert.That(XRControllerRoles.Choose(c, XRHandUsage.None), Is.EqualTo(-1));
            Assert.That(XRControllerRoles.Choose(ReadOnlySpan<XRControllerCandidate>.Empty, XRHandUsage.Right), Is.EqualTo(-1));
        }

        [Test]
        public void AmongTwoClaimingOneHandTrackedThenNewestThenFirstWins()
        {
            ReadOnlySpan<XRControllerCandidate> trackedWins = new[] { C(XRHandUsage.Left, false, 9), C(XRHandUsage.Left, true, 1) };
            Assert.That(XRControllerRoles.Choose(trackedWins, XRHandUsage.Left), Is.EqualTo(1));
            ReadOnlySpan<XRControllerCandidate> newestWins = new[] { C(XRHandUsage.Left, true, 1), C(XRHandUsage.Left, true, 2) };
            Assert.That(XRControllerRoles.Choose(newestWins, XRHandUsage.Left), Is.EqualTo(1));
            ReadOnlySpan<XRControllerCandidate> firstWins = new[] { C(XRHandUsage.Left, true, 2), C(XRHandUsage.Left, true, 2) };
            Assert.That(XRControllerRoles.Choose(firstWins, XRHandUsage.Left), Is.EqualTo(0));
        }
    }
}

namespace EgoMDM.Tests
{
    public class XRPresenceSensorTests
    {
        [Test]
        public void AHeadsetWithoutASensorIsAlwaysWorn()
        {
            var sensor = new XRPresenceSensor();
            Assert.IsTrue(sensor.IsOnHead(false, false));
            Assert.IsTrue(sensor.IsOnHead(false, true));
            Assert.IsFalse(sensor.isTrusted);
        }

        [Test]
        public void ASensorThatNeverSaidPresentIsNotBelieved()
        {
            var sensor = new XRPresenceSensor();
            for (int frame = 0; frame < 100; frame++)
                Assert.IsTrue(sensor.IsOnHead(true, false), "frame " + frame);
        }

        [Test]
        public void OnceTrustedTheSensorTellsWhenTheHeadsetIsTakenOffAndPutBackOn()
        {
            var sensor = new XRPresenceSensor();
            Assert.IsTrue(sensor.IsOnHead(true, true));
            Assert.IsTrue(sensor.isTrusted);
            Assert.IsFalse(sensor.IsOnHead(true, false), "taken off");
            Assert.IsFalse(sensor.IsOnHead(true, false), "still off");
            Assert.IsTrue(sensor.IsOnHead(true, true), "back on");
            sensor.Reset();
            Assert.IsTrue(sensor.IsOnHead(true, false), "a new headset is not trusted yet");
        }
    }
}
