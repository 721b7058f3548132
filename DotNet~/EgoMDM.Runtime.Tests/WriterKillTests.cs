using System;
using System.Diagnostics;
using System.IO;
using System.Threading;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Writers killed mid-write (a real child process, SIGKILL): a BVH being replaced leaves the previous file
    /// intact, and a live session keeps every chunk the writer had completed.
    /// </summary>
    [NonParallelizable]
    public class WriterKillTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-kill-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        static void Kill(Process p)
        {
            try { p.Kill(true); }
            catch (InvalidOperationException) { }
            p.WaitForExit(30000);
        }

        [Test]
        public void KilledBvhWriteLeavesThePreviousFileIntact()
        {
            string target = Path.Combine(_dir, "take.bvh");
            var roots = new Vec3[120];
            var rotations = new Quat[120 * Skeleton.JointCount];
            for (int i = 0; i < rotations.Length; i++) rotations[i] = Quat.Identity;
            BvhWriter.WriteFile(target, BodyShape.Default, roots, rotations);
            byte[] previous = File.ReadAllBytes(target);

            // Big enough (about 150 MB) that the write is still running when a quarter megabyte has appeared.
            using Process child = WriterChildProcess.Start("write-bvh", target, "200000");
            try
            {
                Assert.AreEqual("writing", child.StandardOutput.ReadLine(), "the writer did not start (its errors are on stderr)");
                var clock = Stopwatch.StartNew();
                long written = 0;
                while (written < 256 * 1024)
                {
                    if (child.HasExited) Assert.Fail("the writer finished before it could be killed");
                    if (clock.Elapsed.TotalSeconds > 120) Assert.Fail("the writer wrote nothing");
                    written = 0;
                    foreach (string f in Directory.GetFiles(_dir)) written = Math.Max(written, new FileInfo(f).Length - (f == target ? previous.Length : 0));
                    Thread.Sleep(1);
                }
            }
            finally
            {
                Kill(child);
            }
            CollectionAssert.AreEqual(previous, File.ReadAllBytes(target), "the previous BVH is intact");
            // A killed writer cannot delete its temporary file; it is hidden and recognisable, and the target is not it.
            foreach (string f in Directory.GetFiles(_dir))
                if (f != target) Assert.IsTrue(AtomicFile.IsTemporaryName(Path.GetFileName(f)), f);
        }

        [Test]
        public void KilledRecordingKeepsEveryCompletedChunk()
        {
            // 60 chunks of 4 samples (178 bytes each): 10 KB, which a FileStream's 4 KB buffer would partly hold back.
            const int Chunks = 60;
            string path = Path.Combine(_dir, "live.egosession");
            using (Process child = WriterChildProcess.Start("write-session", path, Chunks.ToString(System.Globalization.CultureInfo.InvariantCulture)))
            {
                try
                {
                    string line = child.StandardOutput.ReadLine();
                    Assert.AreEqual("chunks " + Chunks, line, "the recorder did not get there (its errors are on stderr)");
                }
                finally
                {
                    Kill(child);
                }
            }
            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.AreEqual(1 + Chunks, r.Chunks.Count, "META and every DEVS chunk written: " + string.Join("; ", r.Damage));
            Assert.AreEqual(Chunks * WriterChildProcess.SamplesPerChunk, r.Session.samples.Length, "all but the two samples still in memory");
            for (int i = 0; i < r.Session.samples.Length; i++)
            {
                DeviceSample e = WriterChildProcess.Sample(i), a = r.Session.samples[i];
                Assert.IsTrue(e.device == a.device && e.pose.timestamp == a.pose.timestamp && e.pose.position.Equals(a.pose.position)
                    && e.pose.isTracked == a.pose.isTracked, "sample " + i);
            }
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.MissingEnd, r.Damage[0].Kind);
        }

        [Test]
        public void KilledLiveRecordingKeepsWhatItsFlushesWroteOnTheRecordersSettings()
        {
            string path;
            using (Process child = WriterChildProcess.Start("record-live", _dir, "take"))
            {
                try
                {
                    string line = child.StandardOutput.ReadLine();
                    StringAssert.StartsWith("recorded ", line, "the recorder did not get there (its errors are on stderr)");
                    path = line.Substring("recorded ".Length);
                }
                finally
                {
                    Kill(child);
                }
            }
            // What the live body was fed: its DeviceFeed on the same readings.
            DeviceFeed feed = DeviceFeed.Create(GripToWrist.For(WriterChildProcess.LiveProfile));
            var fed = new System.Collections.Generic.List<DeviceSample>();
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            for (int i = 0; i < WriterChildProcess.LiveFrames; i++)
            {
                feed.Feed(WriterChildProcess.LiveReadings(i), samples, fresh, null);
                for (int d = 0; d < 3; d++) if (fresh[d]) fed.Add(new DeviceSample(d, samples[d]));
            }
            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.MissingEnd, r.Damage[0].Kind, "only the END chunk is missing");
            Session s = r.Session;
            // A prefix of what was recorded, exactly...
            Assert.That(s.samples.Length, Is.LessThanOrEqualTo(fed.Count));
            for (int k = 0; k < s.samples.Length; k++)
            {
                DeviceSample e = fed[k], a = s.samples[k];
                Assert.IsTrue(e.device == a.device && e.pose.timestamp == a.pose.timestamp && e.pose.isTracked == a.pose.isTracked
                    && Vec3.Distance(e.pose.position, a.pose.position) < 1e-6f, "sample " + k);
            }
            for (int f = 0; f < s.FrameCount; f++)
            {
                Assert.AreEqual(WriterChildProcess.LiveTime(f), s.frameTimes[f], "frame " + f);
                Assert.That(Vec3.Distance(WriterChildProcess.LivePose(f).rootPosition, s.rootPositions[f]), Is.LessThan(1e-6f), "frame " + f);
            }
            // ...that loses at most the last flush interval (1 s): every second was flushed as it passed (full chunks alone
            // would lose the last 252 samples, 1.17 s).
            double last = WriterChildProcess.LiveTime(WriterChildProcess.LiveFrames - 1);
            double interval = SessionRecorderSettings.Default.flushInterval;
            Assert.That(s.samples.Length, Is.GreaterThan(0));
            Assert.That(s.samples[s.samples.Length - 1].pose.timestamp, Is.GreaterThanOrEqualTo(last - interval - 1.0 / 72.0), "samples");
            Assert.That(s.frameTimes[s.FrameCount - 1], Is.GreaterThanOrEqualTo(last - interval - 1.0 / 72.0), "body frames");
        }
    }
}
