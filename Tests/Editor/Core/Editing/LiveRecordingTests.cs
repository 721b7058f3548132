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

        /// <summary>72 Hz readings as a headset gives them: moving grips, the left controller lost (rotation only) on
        /// frames 30..44, the right one read twice per timestamp on even frames and disconnected on frame 50.</summary>
        static DeviceReading[] LiveFrame(int i)
        {
            double t = 3.0 + i / 72.0;
            float a = 0.05f * i;
            var head = new Vec3(0.002f * i, 1.6f + 0.01f * (float)Math.Sin(a), 0.001f * i);
            var frame = new DeviceReading[3];
            frame[0] = Reading(head, Quat.YawRotation(0.2f * (float)Math.Sin(a)), t);
            bool lost = i >= 30 && i < 45;
            frame[1] = Reading(head + new Vec3(-0.3f, -0.5f + 0.1f * (float)Math.Sin(a), 0.25f), Quat.AxisAngle(Vec3.UnitX, a), t, tracked: !lost);
            if (lost) frame[1].trackingState = DeviceTrackingFlags.Rotation;
            int stamp = i % 2 == 0 ? i : i - 1;
            frame[2] = Reading(head + new Vec3(0.3f, -0.5f, 0.25f + 0.05f * (float)Math.Cos(a)), Quat.AxisAngle(Vec3.UnitZ, 0.5f * a), 3.0 + stamp / 72.0);
            if (i == 50) frame[2] = DeviceReading.Disconnected(t);
            return frame;
        }

        [Test]
        public void ARecordingReplayedGivesTheSamplesTheLiveBodyWasFed()
        {
            const int Frames = 144;
            const ControllerProfile Profile = ControllerProfile.ValveIndex;
            // The live body: its DeviceFeed (gathering, grip to wrist once for the controllers) on the same readings.
            DeviceFeed live = DeviceFeed.Create(GripToWrist.For(Profile));
            var fed = new System.Collections.Generic.List<DeviceSample>();
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            // The recorder component's path: the editor's settings (default chunks, a flush every second to disk).
            LiveRecording rec = LiveRecording.Start(_dir, "take", BodyShape.Default, 1.7f, Profile, 1.7e9, SessionRecorderSettings.Default);
            for (int i = 0; i < Frames; i++)
            {
                DeviceReading[] frame = LiveFrame(i);
                live.Feed(frame, samples, fresh, null);
                for (int d = 0; d < 3; d++) if (fresh[d]) fed.Add(new DeviceSample(d, samples[d]));
                rec.AddReadings(frame);
                Assert.IsTrue(rec.AddPose(frame[0].timestamp, BodyPose.Rest(BodyShape.Default, new Vec3(0.002f * i, 0.95f, 0f))));
            }
            string path = rec.Recorder.Path;
            rec.Stop();
            Assert.That(fed.Count, Is.LessThan(3 * Frames), "repeats add nothing: the check below would not see a repeat recorded");

            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Session session = r.Session;
            Assert.AreEqual(fed.Count, session.samples.Length);
            for (int k = 0; k < fed.Count; k++)
            {
                DeviceSample e = fed[k], a = session.samples[k];
                string what = "sample " + k + " (device " + e.device + ")";
                Assert.AreEqual(e.device, a.device, what);
                Assert.AreEqual(e.pose.timestamp, a.pose.timestamp, what + " time");
                Assert.AreEqual(e.pose.isTracked, a.pose.isTracked, what + " tracked");
                Assert.That(Vec3.Distance(e.pose.position, a.pose.position), Is.LessThan(1e-6f), what + " position");
                Assert.That(Math.Abs(Quat.Dot(e.pose.rotation, a.pose.rotation)), Is.GreaterThan(1f - 1e-6f), what + " rotation");
            }

            // Replayed: at each frame the replay's last delivered device is the last sample the live body had been fed
            // by the frame's time plus the replay's one tick of look-ahead, as recorded (not turned a second time).
            var replay = new SessionReplay(session, ReplayTestData.Tracker(), 3);
            Assert.AreEqual(Frames, replay.FrameCount);
            replay.Run(null);
            for (int f = 0; f < Frames; f++)
            {
                double due = replay.FrameTime(f) + 1.0 / 60.0;
                for (int d = 0; d < 3; d++)
                {
                    DevicePose last = default;
                    foreach (DeviceSample s in fed) if (s.device == d && s.pose.timestamp <= due) last = s.pose;
                    Vec3 p = replay.DevicePosition(f, (Device)d, out bool tracked);
                    Assert.That(Vec3.Distance(last.position, p), Is.LessThan(1e-6f), "frame " + f + " device " + d);
                    Assert.AreEqual(last.isTracked, tracked, "frame " + f + " device " + d + " tracked");
                }
            }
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
