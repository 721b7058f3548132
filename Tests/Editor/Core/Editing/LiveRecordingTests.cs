using System;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The recorder component's core: what the body was fed goes into the file, nothing else, never over a file.</summary>
    public class LiveRecordingTests
    {
        string _dir;

        [SetUp] public void SetUp() { _dir = Path.Combine(Path.GetTempPath(), "egomdm-live-" + Guid.NewGuid().ToString("N")); }
        [TearDown] public void TearDown() { if (Directory.Exists(_dir)) Directory.Delete(_dir, true); }

        static DeviceReading Reading(Vec3 p, Quat q, double t, bool tracked = true) => new DeviceReading
        {
            connected = true, isTracked = tracked, trackingState = DeviceTrackingFlags.Position | DeviceTrackingFlags.Rotation,
            position = p, rotation = q, timestamp = t,
        };

        [Test]
        public void ControllersAreRecordedAtTheWristRepeatsOnceAndPosesAsGroundTruth()
        {
            BodyShape shape = BodyShape.Default;
            LiveRecording rec = LiveRecording.Start(_dir, "take", shape, 0f, ControllerProfile.MetaQuestTouch, 1.7e9, SessionRecorderSettings.Default);
            Quat grip = Quat.YawRotation(0.3f);
            var frame = new DeviceReading[3];
            for (int i = 0; i < 10; i++)
            {
                double t = 1.0 + i / 72.0;
                frame[0] = Reading(new Vec3(0, 1.6f, 0), Quat.Identity, t);
                frame[1] = Reading(new Vec3(-0.3f, 1.1f, 0.2f), grip, t, tracked: i < 5);
                frame[2] = Reading(new Vec3(0.3f, 1.1f, 0.2f), grip, t);
                Assert.AreEqual(3, rec.AddReadings(frame));
                Assert.AreEqual(0, rec.AddReadings(frame), "the same readings again are no new samples");
                Assert.IsTrue(rec.AddPose(t, BodyPose.Rest(shape, Vec3.Zero)));
            }
            Assert.IsTrue(rec.Recorder.IsLost(Device.LeftController));
            string path = rec.Recorder.Path;
            rec.Stop();
            Assert.IsFalse(rec.IsRecording);
            Assert.AreEqual(0, rec.AddReadings(frame), "nothing after the stop");

            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Assert.AreEqual(30, r.Session.samples.Length);
            Assert.AreEqual(10, r.Session.FrameCount);
            Assert.AreEqual("MetaQuestTouch", r.Session.metadata.GetTag(LiveRecording.ControllerProfileTag));
            GripToWrist g = GripToWrist.For(ControllerProfile.MetaQuestTouch);
            DevicePose raw = new DevicePose(new Vec3(-0.3f, 1.1f, 0.2f), grip, true, 1.0);
            DevicePose expected = g.Apply(Device.LeftController, raw);
            DevicePose left = r.Session.SamplesOf(1)[0];
            Assert.AreEqual(expected.rotation.w, left.rotation.w, 1e-6f);
            Assert.AreEqual(expected.rotation.z, left.rotation.z, 1e-6f);
            Assert.AreNotEqual(grip.w, left.rotation.w, "the wrist, not the grip");
            Assert.AreEqual(Quat.Identity.w, r.Session.SamplesOf(0)[0].rotation.w, "the head as read");
            Assert.IsFalse(r.Session.SamplesOf(1)[7].isTracked);

            LiveRecording again = LiveRecording.Start(_dir, "take", shape, 0f, ControllerProfile.Generic, 0, SessionRecorderSettings.Default);
            Assert.AreNotEqual(path, again.Recorder.Path, "a second take never replaces the first");
            again.Stop();
            Assert.AreEqual(30, SessionReader.ReadFile(path).Session.samples.Length);
        }

        [Test]
        public void AFolderThatCannotBeWrittenIsRefusedAndNothingIsCreated()
        {
            Directory.CreateDirectory(_dir);
            string blocker = Path.Combine(_dir, "file");
            File.WriteAllText(blocker, "x");
            Assert.Throws<SessionRecordingException>(() =>
                LiveRecording.Start(Path.Combine(blocker, "sub"), "take", BodyShape.Default, 0f, ControllerProfile.Generic, 0, SessionRecorderSettings.Default));
            Assert.AreEqual("x", File.ReadAllText(blocker));
            Assert.AreEqual(1, Directory.GetFileSystemEntries(_dir).Length);
        }
    }
}
