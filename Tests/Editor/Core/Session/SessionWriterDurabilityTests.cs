using System;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// What a live recording keeps when the app dies: every chunk written so far reaches the OS at once (not the
    /// stream's buffer), a durable flush forces it to disk, and a recording never replaces an existing file.
    /// </summary>
    public class SessionWriterDurabilityTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-writer-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        /// <summary>Counts the flushes a writer asks of its stream.</summary>
        sealed class CountingStream : MemoryStream
        {
            public int flushes;
            public override void Flush() { flushes++; base.Flush(); }
        }

        static void AppendSamples(SessionWriter w, int from, int count)
        {
            for (int i = from; i < from + count; i++)
            {
                DeviceSample s = SessionTestData.Sample(i);
                Assert.IsTrue(w.AppendSample(s.device, s.pose));
            }
        }

        [Test]
        public void EveryChunkLeavesTheStreamBufferAsItIsWritten()
        {
            var target = new MemoryStream();
            using (var buffered = new BufferedStream(target, 1 << 20))
            using (var w = new SessionWriter(buffered, SessionTestData.GoldenMetadata(), 4, 2, leaveOpen: true))
            {
                AppendSamples(w, 0, 12);  // three DEVS chunks, no Flush call
                SessionReadResult r = SessionReader.Read(target.ToArray());
                Assert.AreEqual(4, r.Chunks.Count, "META and three DEVS chunks are past the buffer: " + string.Join("; ", r.Damage));
                Assert.AreEqual(12, r.Session.samples.Length);
                AppendSamples(w, 12, 2);  // pending in the writer, not yet a chunk
                Assert.AreEqual(12, SessionReader.Read(target.ToArray()).Session.samples.Length);
            }
        }

        [Test]
        public void LiveFileKeepsEveryCompleteChunkWhileOpen()
        {
            string path = Path.Combine(_dir, "live.egosession");
            using (SessionWriter w = SessionWriter.CreateFile(path, SessionTestData.GoldenMetadata(), 4, 2))
            {
                AppendSamples(w, 0, 40);
                // What a crash right now would leave: the file as the OS has it.
                byte[] now;
                using (var f = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.ReadWrite))
                {
                    now = new byte[f.Length];
                    int read = 0;
                    while (read < now.Length) read += f.Read(now, read, now.Length - read);
                }
                SessionReadResult r = SessionReader.Read(now);
                Assert.AreEqual(11, r.Chunks.Count, "META and ten DEVS chunks");
                Assert.AreEqual(40, r.Session.samples.Length);
                Assert.AreEqual(1, r.Damage.Count);
                Assert.AreEqual(SessionDamageKind.MissingEnd, r.Damage[0].Kind);
            }
            Assert.IsTrue(SessionReader.ReadFile(path).IsClean, "closed cleanly by Dispose");
        }

        [Test]
        public void DurableFlushWritesThePendingChunksToDisk()
        {
            string path = Path.Combine(_dir, "durable.egosession");
            using (SessionWriter w = SessionWriter.CreateFile(path, SessionTestData.GoldenMetadata(), 100, 50))
            {
                AppendSamples(w, 0, 7);
                w.Flush(true);
                using (var f = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.ReadWrite))
                {
                    var now = new byte[f.Length];
                    int read = 0;
                    while (read < now.Length) read += f.Read(now, read, now.Length - read);
                    Assert.AreEqual(7, SessionReader.Read(now).Session.samples.Length);
                }
            }
            var counting = new CountingStream();
            var mw = new SessionWriter(counting, SessionTestData.GoldenMetadata(), 100, 50, leaveOpen: true);
            int before = counting.flushes;
            AppendSamples(mw, 0, 3);
            mw.Flush(true);  // not a file: an ordinary flush
            Assert.Greater(counting.flushes, before);
            Assert.AreEqual(3, SessionReader.Read(counting.ToArray()).Session.samples.Length);
        }

        [Test]
        public void ALiveRecordingNeverReplacesAFile()
        {
            string path = Path.Combine(_dir, "taken.egosession");
            File.WriteAllText(path, "an earlier recording");
            Assert.Throws<IOException>(() => SessionWriter.CreateFile(path, SessionTestData.GoldenMetadata()));
            Assert.AreEqual("an earlier recording", File.ReadAllText(path));
            Session bad = SessionTestData.GoldenSession();
            bad.metadata.devices.Clear();
            string fresh = Path.Combine(_dir, "fresh.egosession");
            Assert.Throws<ArgumentException>(() => SessionWriter.CreateFile(fresh, bad.metadata));
            Assert.IsFalse(File.Exists(fresh), "a refused recording leaves no file");
        }
    }
}
