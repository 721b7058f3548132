using System;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SessionLoadTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-load-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        string Write(string name, byte[] bytes)
        {
            string path = Path.Combine(_dir, name);
            File.WriteAllBytes(path, bytes);
            return path;
        }

        [Test]
        public void ACleanSessionLoads()
        {
            string path = Write("ok.egosession", SessionWriter.ToBytes(ReplayTestData.Walk(1.0)));
            Assert.IsTrue(SessionLoad.TryRead(path, out SessionReadResult r, out string error), error);
            Assert.IsNull(SessionLoad.DamageWarning(r));
        }

        [Test]
        public void ANewerMajorVersionIsRefusedAndTheFileKept()
        {
            byte[] bytes = SessionWriter.ToBytes(ReplayTestData.Walk(1.0));
            bytes[8] = 2;
            LittleEndian.WriteU32(bytes, 12, Crc32.Compute(new ReadOnlySpan<byte>(bytes, 0, 12)));
            string path = Write("new.egosession", bytes);
            Assert.IsFalse(SessionLoad.TryRead(path, out SessionReadResult r, out string error));
            Assert.IsNull(r);
            StringAssert.Contains("version 2.0 is not supported", error);
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(path));
        }

        [Test]
        public void ADamagedChunkLoadsWithAWarningAndTheRestRecovered()
        {
            Session s = ReplayTestData.Walk(1.0);
            byte[] bytes = SessionWriter.ToBytes(s, samplesPerChunk: 32, framesPerChunk: 20);
            SessionChunkInfo second = SessionReader.Read(bytes).Chunks[2];
            Assert.AreEqual(SessionFormat.TypeDevices, second.Type);
            bytes[(int)second.Offset + SessionFormat.ChunkHeaderSize + 10] ^= 0xFF;
            string path = Write("hurt.egosession", bytes);
            Assert.IsTrue(SessionLoad.TryRead(path, out SessionReadResult r, out string error), error);
            Assert.AreEqual(s.samples.Length - 32, r.Session.samples.Length, "only the damaged chunk's samples are lost");
            Assert.AreEqual(s.FrameCount, r.Session.FrameCount);
            StringAssert.Contains("damaged", SessionLoad.DamageWarning(r));
            StringAssert.Contains("chunk #2", SessionLoad.DamageWarning(r));
        }

        [Test]
        public void ASessionWithoutHeadSamplesIsRefusedWithWhatWasRead()
        {
            string path = Write("nohead.egosession", SessionWriter.ToBytes(ReplayTestData.Walk(1.0, withHead: false)));
            Assert.IsFalse(SessionLoad.TryRead(path, out SessionReadResult r, out string error));
            Assert.IsNotNull(r, "what was read is still given");
            StringAssert.Contains("no head samples", error);
        }

        [Test]
        public void MissingAndForeignFilesAreRefused()
        {
            Assert.IsFalse(SessionLoad.TryRead(Path.Combine(_dir, "none.egosession"), out _, out string missing));
            StringAssert.Contains("no such file", missing);
            Assert.IsFalse(SessionLoad.TryRead(Write("text.egosession", new byte[] { 65, 66, 67 }), out _, out string foreign));
            StringAssert.Contains("not a readable session", foreign);
            Assert.IsFalse(SessionLoad.TryRead(null, out _, out _));
        }
    }
}
