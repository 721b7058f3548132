#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
using System;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.InputSystem;
using UnityEngine.InputSystem.Utilities;
using InputSystemUsages = UnityEngine.InputSystem.CommonUsages;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>The Input System source against fake OpenXR-like devices (no headset needed).</summary>
    public class InputSystemDeviceSourceTests : InputTestFixture
    {
        static readonly Quat Turned = Quat.NormalizeSafe(new Quat(0.1f, 0.3f, -0.05f, 0.95f));

        static DevicePose Pose(float x, bool tracked, double t) =>
            new DevicePose(new Vec3(x, 1.2f + x, 0.3f - x), Turned, tracked, t);

        static DeviceReading[] ReadAll(IDeviceSource source)
        {
            var readings = new DeviceReading[DevicePose.DeviceCount];
            source.Read(readings);
            return readings;
        }

        static void AssertReading(DeviceReading expected, DeviceReading actual, string what)
        {
            Assert.AreEqual(expected.connected, actual.connected, what + " connected");
            Assert.AreEqual(expected.isTracked, actual.isTracked, what + " isTracked");
            Assert.AreEqual(expected.trackingState, actual.trackingState, what + " trackingState");
            Assert.AreEqual(expected.position, actual.position, what + " position");
            Assert.AreEqual(expected.rotation, actual.rotation, what + " rotation");
            Assert.AreEqual(expected.timestamp, actual.timestamp, 1e-9, what + " timestamp");
        }

        [Test]
        public void ReadsTheHeadsetsCentreEyeAndTheControllersGripPosesWithTheirFlagsAndTimes()
        {
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            DevicePose head = Pose(0.0f, true, 1.00), left = Pose(-0.3f, true, 1.01), right = Pose(0.3f, true, 1.02);
            rig.Feed(Device.Head, head);
            rig.Feed(Device.LeftController, left);
            rig.Feed(Device.RightController, right);

            DeviceReading[] r = ReadAll(new InputSystemDeviceSource());
            AssertReading(SessionDeviceSource.ReadingOf(head), r[(int)Device.Head], "head");
            AssertReading(SessionDeviceSource.ReadingOf(left), r[(int)Device.LeftController], "left");
            AssertReading(SessionDeviceSource.ReadingOf(right), r[(int)Device.RightController], "right");
        }

        [Test]
        public void AnUntrackedControllerReadsUntrackedWithItsRotationOnlySoTheCoreMasksIt()
        {
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            rig.Feed(Device.LeftController, Pose(-0.3f, true, 1.0));
            rig.Feed(Device.LeftController, Pose(-0.4f, false, 1.1));
            DeviceReading left = ReadAll(new InputSystemDeviceSource())[(int)Device.LeftController];
            Assert.IsTrue(left.connected);
            Assert.IsFalse(left.isTracked);
            Assert.AreEqual(DeviceTrackingFlags.Rotation, left.trackingState);
            Assert.AreEqual(Turned, left.rotation);
            Assert.AreEqual(1.1, left.timestamp, 1e-9);
        }

        [Test]
        public void ControllersThatSwapHandsSwapRolesOnTheNextRead()
        {
            var rig = new FakeXRRig(this);
            rig.Feed(Device.LeftController, Pose(-0.3f, true, 1.0));
            rig.Feed(Device.RightController, Pose(0.3f, true, 1.0));
            var source = new InputSystemDeviceSource();
            Assert.AreEqual(-0.3f, ReadAll(source)[(int)Device.LeftController].position.x);

            InputSystem.SetDeviceUsage(rig.left, InputSystemUsages.RightHand);
            InputSystem.SetDeviceUsage(rig.right, InputSystemUsages.LeftHand);
            DeviceReading[] r = ReadAll(source);
            Assert.AreEqual(0.3f, r[(int)Device.LeftController].position.x, "the old right controller is now the left hand");
            Assert.AreEqual(-0.3f, r[(int)Device.RightController].position.x);
        }

        [Test]
        public void ADisconnectMidSessionReadsAsDisconnectedAndNeverThrows()
        {
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            var source = new InputSystemDeviceSource();
            for (int frame = 0; frame < 30; frame++)
            {
                double t = 1.0 + frame / 60.0;
                if (frame == 10) rig.Disconnect(Device.RightController);
                if (frame == 20) rig.Disconnect(Device.Head);
                if (rig.head != null) rig.Feed(Device.Head, Pose(0f, true, t));
                rig.Feed(Device.LeftController, Pose(-0.3f, true, t));
                if (rig.right != null) rig.Feed(Device.RightController, Pose(0.3f, true, t));
                DeviceReading[] r = null;
                Assert.DoesNotThrow(() => r = ReadAll(source), "frame " + frame);
                Assert.AreEqual(frame < 10, r[(int)Device.RightController].connected, "right at frame " + frame);
                Assert.AreEqual(frame < 20, r[(int)Device.Head].connected, "head at frame " + frame);
                Assert.IsTrue(r[(int)Device.LeftController].isTracked, "left at frame " + frame);
            }
            var back = FakeXRRig.AddController(InputSystemUsages.RightHand);
            Assert.IsTrue(ReadAll(source)[(int)Device.RightController].connected, "a controller that reconnects is read again");
            Assert.IsNotNull(back);
        }

        [Test]
        public void AHeadsetTakenOffReadsAsAnUntrackedHeadAndAsTrackedOnceBackOn()
        {
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            rig.Feed(Device.Head, Pose(0f, true, 1.0));
            var source = new InputSystemDeviceSource();
            Assert.IsTrue(ReadAll(source)[(int)Device.Head].isTracked);

            rig.SetPresence(false, 1.1);
            rig.Feed(Device.Head, Pose(0f, true, 1.2));   // the runtime may keep tracking a headset on the desk
            DeviceReading off = ReadAll(source)[(int)Device.Head];
            Assert.IsTrue(off.connected);
            Assert.IsFalse(off.isTracked);
            Assert.AreEqual(DeviceTrackingFlags.None, off.trackingState);

            rig.SetPresence(true, 1.3);
            rig.Feed(Device.Head, Pose(0f, true, 1.4));
            Assert.IsTrue(ReadAll(source)[(int)Device.Head].isTracked);
        }

        [Test]
        public void AHeadsetWhosePresenceSensorNeverSaidPresentIsTakenAsWorn()
        {
            // A runtime without presence sensing leaves userPresence released: the body must not freeze.
            var rig = new FakeXRRig(this);
            rig.Feed(Device.Head, Pose(0f, true, 1.0));
            Assert.IsTrue(ReadAll(new InputSystemDeviceSource())[(int)Device.Head].isTracked);
        }

        [Test]
        public void TimestampsAreTheDevicesLastUpdateSoAnUnchangedPoseKeepsItsTime()
        {
            var rig = new FakeXRRig(this);
            rig.Feed(Device.LeftController, Pose(-0.3f, true, 2.0));
            var source = new InputSystemDeviceSource();
            Assert.AreEqual(2.0, ReadAll(source)[(int)Device.LeftController].timestamp, 1e-9);
            currentTime = 2.5;
            InputSystem.Update();
            Assert.AreEqual(2.0, ReadAll(source)[(int)Device.LeftController].timestamp, 1e-9, "no new event, no new time");
            rig.Feed(Device.LeftController, Pose(-0.2f, true, 2.6));
            Assert.AreEqual(2.6, ReadAll(source)[(int)Device.LeftController].timestamp, 1e-9);
        }

        [Test]
        public void ReadingDoesNotAllocateAfterTheFirstFrame()
        {
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            var source = new InputSystemDeviceSource();
            var readings = new DeviceReading[DevicePose.DeviceCount];
            var allocations = new GcAllocations();
            for (int frame = 0; frame < 120; frame++)
            {
                double t = 1.0 + frame / 60.0;
                rig.Feed(Device.Head, Pose(0f, true, t));
                rig.Feed(Device.LeftController, Pose(-0.3f, frame % 20 < 10, t));
                rig.Feed(Device.RightController, Pose(0.3f, true, t));
                if (frame < 2) source.Read(readings);
                else allocations.Measure(() => source.Read(readings));
            }
            Assert.AreEqual(0, allocations.Count, "GC allocations in 118 reads");
        }
    }
}
#endif
