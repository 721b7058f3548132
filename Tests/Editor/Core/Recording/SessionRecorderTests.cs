using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SessionRecorderTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-recorder-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        static SessionRecorderSettings Small(double interval = 0.0) => new SessionRecorderSettings
        {
            samplesPerChunk = 16, framesPerChunk = 4, flushInterval = interval, syncToDisk = false,
        };

        static DeviceReading Reading(Vec3 p, double t, bool tracked = true) => new DeviceReading
        {
            connected = true, isTracked = tracked,
            trackingState = tracked ? DeviceTrackingFlags.PositionAndRotation : DeviceTrackingFlags.Rotation,
            position = p, rotation = Quat.YawRotation((float)t), timestamp = t,
        };

        /// <summary>Records frames of readings (the left controller lost on frames 20..29) and a body pose every other frame.</summary>
        static void RecordFrames(SessionRecorder r, int from, int count, bool check = true)
        {
            var readings = new DeviceReading[3];
            BodyShape shape = BodyShape.Default;
            for (int f = from; f < from + count; f++)
            {
                double t = 2.0 + f / 60.0;
                var head = new Vec3(0.01f * f, 1.6f, 0f);
                readings[0] = Reading(head, t);
                readings[1] = Reading(head + new Vec3(-0.3f, -0.4f, 0.2f), t, tracked: f < 20 || f >= 30);
                readings[2] = Reading(head + new Vec3(0.3f, -0.4f, 0.2f), t);
                r.RecordReadings(readings);
                if (f % 2 == 0 && !r.RecordBodyPose(t, BodyPose.Rest(shape, new Vec3(0.01f * f, 0.95f, 0f))) && check) Assert.Fail("body pose refused at frame " + f);
            }
        }

        [Test]
        public void ACutAtEveryByteLosesAtMostTheChunkItFallsIn()
        {
            var ms = new MemoryStream();
            using (var r = new SessionRecorder(ms, SessionMetadata.ForHeadAndControllers(72f), Small(0.1), leaveOpen: true))
                RecordFrames(r, 0, 30);
            byte[] bytes = ms.ToArray();
            SessionReadResult full = SessionReader.Read(bytes);
            Assert.IsTrue(full.IsClean, string.Join("; ", full.Damage));
            Assert.AreEqual(90, full.Session.samples.Length);
            Assert.AreEqual(15, full.Session.FrameCount);
            int cuts = 0;
            for (int length = SessionFormat.Magic.Length; length < bytes.Length; length++)
            {
                // What a crash after `length` bytes keeps: every chunk that ended by then.
                int samples = 0, frames = 0;
                foreach (SessionChunkInfo c in full.Chunks)
                {
                    if (c.Offset + SessionFormat.ChunkOverhead + c.PayloadLength > length) break;
                    if (c.Type == SessionFormat.TypeDevices) samples += (c.PayloadLength - SessionFormat.RecordTableHeaderSize) / SessionFormat.SampleRecordSize;
                    if (c.Type == SessionFormat.TypeBody) frames += (c.PayloadLength - SessionFormat.RecordTableHeaderSize) / SessionFormat.BodyRecordSize;
                }
                SessionReadResult cut = SessionReader.Read(new ReadOnlySpan<byte>(bytes, 0, length));
                Session s = cut.Session;
                Assert.AreEqual(samples, s.samples.Length, "samples kept after a cut at byte " + length);
                Assert.AreEqual(frames, s.FrameCount, "frames kept after a cut at byte " + length);
                bool prefix = true;
                for (int i = 0; i < samples; i++)
                    prefix &= full.Session.samples[i].pose.timestamp == s.samples[i].pose.timestamp && full.Session.samples[i].device == s.samples[i].device;
                for (int f = 0; f < frames; f++) prefix &= full.Session.frameTimes[f] == s.frameTimes[f];
                if (!prefix) Assert.Fail("the kept samples and frames are not the first ones after a cut at byte " + length);
                Assert.IsTrue(cut.HasDamage(SessionDamageKind.MissingEnd) || length < SessionFormat.HeaderSize, "a cut recording says it was not closed");
                cuts++;
            }
            Assert.Greater(cuts, 10000);
        }

        [Test]
        public void PendingRecordsAreWrittenEveryFlushIntervalOfSessionTime()
        {
            var ms = new MemoryStream();
            var settings = new SessionRecorderSettings { samplesPerChunk = 1000, framesPerChunk = 1000, flushInterval = 0.25, syncToDisk = false };
            using (var r = new SessionRecorder(ms, SessionMetadata.ForHeadAndControllers(72f), settings, leaveOpen: true))
            {
                RecordFrames(r, 0, 14);  // 13/60 s: under the interval, nothing but the header and META
                Assert.AreEqual(0, SessionReader.Read(ms.ToArray()).Session.samples.Length);
                RecordFrames(r, 14, 2);  // 15/60 s: the interval is reached
                SessionReadResult now = SessionReader.Read(ms.ToArray());
                Assert.AreEqual(46, now.Session.samples.Length, "everything up to the sample that reached the interval");
                Assert.AreEqual(8, now.Session.FrameCount);
                Assert.AreEqual(r.BytesWritten, ms.Length);
            }
        }

        [Test]
        public void ItReportsElapsedTimeBytesAndTrackingLoss()
        {
            var ms = new MemoryStream();
            var r = new SessionRecorder(ms, SessionMetadata.ForHeadAndControllers(72f), Small(), leaveOpen: true);
            Assert.AreEqual(0.0, r.ElapsedSeconds);
            RecordFrames(r, 0, 25);
            Assert.AreEqual(24 / 60.0, r.ElapsedSeconds, 1e-9);
            Assert.IsTrue(r.IsLost(Device.LeftController));
            List<TrackingLossMarker> open = r.TrackingLossMarkers;
            Assert.AreEqual(1, open.Count);
            Assert.AreEqual(Device.LeftController, open[0].Device);
            Assert.IsTrue(open[0].IsOpen);
            RecordFrames(r, 25, 15);
            List<TrackingLossMarker> m = r.TrackingLossMarkers;
            Assert.AreEqual(1, m.Count);
            Assert.AreEqual(2.0 + 20 / 60.0, m[0].Start, 1e-12);
            Assert.AreEqual(2.0 + 30 / 60.0, m[0].End, 1e-12);
            Assert.AreEqual(ms.Length, r.BytesWritten);
            Assert.AreEqual(120, r.SampleCount);
            Assert.AreEqual(20, r.FrameCount);
            r.Finish();
            Assert.IsFalse(r.IsRecording);
            Assert.IsFalse(r.RecordBodyPose(9.0, default), "nothing after Finish");
            Session s = SessionReader.Read(ms.ToArray()).Session;
            List<TrackingLossMarker> fromFile = TrackingLossMarker.Of(s);
            Assert.AreEqual(1, fromFile.Count, "the file's samples give the same markers");
            Assert.AreEqual(m[0].Start, fromFile[0].Start);
            Assert.AreEqual(m[0].End, fromFile[0].End);
        }

        [Test]
        public void AnExistingFileIsNeverReplacedTheNextFreeNameIsTaken()
        {
            string first = Path.Combine(_dir, "take.egosession");
            File.WriteAllBytes(first, new byte[] { 1, 2, 3 });
            File.WriteAllBytes(Path.Combine(_dir, "take (1).egosession"), new byte[] { 4 });
            Assert.AreEqual(Path.Combine(_dir, "take (2).egosession"), SessionRecorder.AvailablePath(_dir, "take"));
            string path;
            using (SessionRecorder r = SessionRecorder.CreateFile(_dir, "take.egosession", SessionMetadata.ForHeadAndControllers(72f), Small()))
            {
                path = r.Path;
                RecordFrames(r, 0, 10);
            }
            Assert.AreEqual(Path.Combine(_dir, "take (2).egosession"), path);
            CollectionAssert.AreEqual(new byte[] { 1, 2, 3 }, File.ReadAllBytes(first), "the old recording is untouched");
            CollectionAssert.AreEqual(new byte[] { 4 }, File.ReadAllBytes(Path.Combine(_dir, "take (1).egosession")));
            SessionReadResult read = SessionReader.ReadFile(path);
            Assert.IsTrue(read.IsClean, string.Join("; ", read.Damage));
            Assert.AreEqual(30, read.Session.samples.Length);
        }

        [Test]
        public void AFolderThatCannotBeWrittenIsRefusedClearly()
        {
            string file = Path.Combine(_dir, "not-a-folder");
            File.WriteAllText(file, "x");
            var e = Assert.Throws<SessionRecordingException>(() =>
                SessionRecorder.CreateFile(Path.Combine(file, "sub"), "take", SessionMetadata.ForHeadAndControllers(72f), Small()));
            StringAssert.Contains("cannot record in", e.Message);
            StringAssert.Contains("not-a-folder", e.Message);
            Assert.AreEqual("x", File.ReadAllText(file), "nothing touched");
            Assert.Throws<SessionRecordingException>(() => SessionRecorder.CreateFile(_dir, "../escape", SessionMetadata.ForHeadAndControllers(72f), Small()));
            Assert.Throws<SessionRecordingException>(() => SessionRecorder.CreateFile(_dir, " ", SessionMetadata.ForHeadAndControllers(72f), Small()));
            Assert.AreEqual(1, Directory.GetFileSystemEntries(_dir).Length);
        }

        /// <summary>A stream that fails (disk full) once it holds more than a given number of bytes.</summary>
        sealed class FullDisk : MemoryStream
        {
            readonly long _capacity;
            public FullDisk(long capacity) { _capacity = capacity; }
            public override void Write(byte[] buffer, int offset, int count)
            {
                if (Length + count > _capacity) throw new IOException("There is not enough space on the disk.");
                base.Write(buffer, offset, count);
            }
        }

        [Test]
        public void AWriteFailureStopsTheRecordingAndKeepsWhatWasWritten()
        {
            var disk = new FullDisk(3000);
            var r = new SessionRecorder(disk, SessionMetadata.ForHeadAndControllers(72f), Small(), leaveOpen: true);
            Assert.DoesNotThrow(() => RecordFrames(r, 0, 60, check: false));
            Assert.IsTrue(r.IsFaulted);
            Assert.IsFalse(r.IsRecording);
            StringAssert.Contains("not enough space", r.Error);
            StringAssert.Contains("recording stopped", r.Error);
            Assert.IsFalse(r.RecordSample(Device.Head, new DevicePose(Vec3.Zero, Quat.Identity, true, 99.0)));
            Assert.DoesNotThrow(() => r.Finish());
            SessionReadResult read = SessionReader.Read(disk.ToArray());
            Assert.Greater(read.Session.samples.Length, 0, "the chunks written before the failure are read back");
            Assert.LessOrEqual(read.Session.samples.Length, r.SampleCount);
        }

        [Test]
        public void ASessionOfANewerMajorVersionIsRefusedWithAMessage()
        {
            var ms = new MemoryStream();
            using (var r = new SessionRecorder(ms, SessionMetadata.ForHeadAndControllers(72f), Small(), leaveOpen: true))
                RecordFrames(r, 0, 5);
            byte[] bytes = ms.ToArray();
            bytes[8] = 2; // major version 2
            LittleEndian.WriteU32(bytes, 12, Crc32.Compute(new ReadOnlySpan<byte>(bytes, 0, 12)));
            var e = Assert.Throws<SessionFormatException>(() => SessionReader.Read(bytes));
            StringAssert.Contains("2", e.Message);
            Assert.IsFalse(SessionReplay.TryCreate(null, ReplayTestData.Tracker(), 1, out _, out string error));
            Assert.IsNotNull(error);
        }
    }
}
