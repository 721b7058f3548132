using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SessionRoundTripTests
    {
        [Test]
        public void WholeSessionRoundTripsExactly()
        {
            Session s = SessionTestData.GoldenSession(50, 7);
            SessionReadResult r = SessionReader.Read(SessionWriter.ToBytes(s, 8, 3));
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            SessionAssert.SessionsEqual(s, r.Session);
        }

        [Test]
        public void CanonicalLayoutIsMetaDevicesBodyEnd()
        {
            byte[] bytes = SessionWriter.ToBytes(SessionTestData.GoldenSession(), SessionTestData.GoldenSamplesPerChunk, SessionTestData.GoldenFramesPerChunk);
            SessionReadResult r = SessionReader.Read(bytes);
            var types = new List<string>();
            for (int i = 0; i < r.Chunks.Count; i++)
            {
                types.Add(SessionFormat.TypeName(r.Chunks[i].Type));
                Assert.AreEqual((uint)i, r.Chunks[i].Sequence);
            }
            CollectionAssert.AreEqual(new[] { "META", "DEVS", "DEVS", "DEVS", "BODY", "BODY", "END " }, types);
            // 10 samples in chunks of 4: 4, 4, 2; 3 frames in chunks of 2: 2, 1.
            Assert.AreEqual(6 + 4 * 38, r.Chunks[1].PayloadLength);
            Assert.AreEqual(6 + 2 * 38, r.Chunks[3].PayloadLength);
            Assert.AreEqual(6 + 1 * 636, r.Chunks[5].PayloadLength);
            Assert.AreEqual(bytes.Length, r.Chunks[6].Offset + 28);
        }

        [Test]
        public void HeaderBytesAreAsSpecified()
        {
            byte[] b = SessionWriter.ToBytes(SessionTestData.GoldenSession(1, 0));
            CollectionAssert.AreEqual(new byte[] { 0x45, 0x47, 0x4F, 0x53, 0x45, 0x53, 0x53, 0x00, 1, 0, 0, 0 }, new ArraySegment<byte>(b, 0, 12));
            Assert.AreEqual(Crc32.Compute(new ReadOnlySpan<byte>(b, 0, 12)), BitConverter.ToUInt32(b, 12));
            CollectionAssert.AreEqual(new byte[] { (byte)'C', (byte)'H', (byte)'N', (byte)'K', (byte)'M', (byte)'E', (byte)'T', (byte)'A', 0, 0, 0, 0 },
                new ArraySegment<byte>(b, 16, 12));
        }

        [Test]
        public void SessionWithoutShapeTagsOrGroundTruth()
        {
            var s = new Session { metadata = SessionMetadata.ForHeadAndControllers(90f) };
            s.samples = new[] { new DeviceSample(2, new DevicePose(new Vec3(1, 2, 3), Quat.Identity, false, 0.25)) };
            SessionReadResult r = SessionReader.Read(SessionWriter.ToBytes(s));
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Assert.IsNull(r.Session.metadata.restOffsets);
            Assert.IsFalse(r.Session.HasGroundTruth);
            SessionAssert.SessionsEqual(s, r.Session);
            Assert.AreEqual(1, r.Session.SamplesOf(2).Length);
            Assert.AreEqual(0, r.Session.SamplesOf(0).Length);
        }

        [Test]
        public void LiveRecordingKeepsAppendOrderAcrossFlushes()
        {
            var ms = new MemoryStream();
            var w = new SessionWriter(ms, SessionTestData.GoldenMetadata(), 7, 5, leaveOpen: true);
            for (int i = 0; i < 40; i++)
            {
                DeviceSample s = SessionTestData.Sample(i);
                Assert.IsTrue(w.AppendSample(s.device, s.pose));
                if (i % 9 == 0) w.Flush();
            }
            w.Flush();
            w.Flush();  // nothing pending: must not write an empty chunk
            w.Dispose();
            SessionReadResult r = SessionReader.Read(ms.ToArray());
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Assert.AreEqual(40, r.Session.samples.Length);
            for (int i = 0; i < 40; i++) SessionAssert.SampleEqual(SessionTestData.Sample(i), r.Session.samples[i], "sample " + i);
            foreach (SessionChunkInfo c in r.Chunks)
                if (c.Type == SessionFormat.TypeDevices) Assert.Greater(c.PayloadLength, 6);
            Assert.IsFalse(w.AppendSample(0, default), "appending after close is refused");
        }

        [Test]
        public void SamplesOfPreservesPerDeviceOrder()
        {
            Session s = SessionTestData.GoldenSession(30, 0);
            DevicePose[] left = SessionReader.Read(SessionWriter.ToBytes(s)).Session.SamplesOf(1);
            Assert.AreEqual(10, left.Length);
            for (int k = 0; k < left.Length; k++) Assert.AreEqual(SessionTestData.Sample(3 * k + 1).pose.timestamp, left[k].timestamp);
        }

        [Test]
        public void WriterRefusesUnknownDeviceAndBadFrameSpans()
        {
            var w = new SessionWriter(new MemoryStream(), SessionMetadata.ForHeadAndControllers(72f));
            Assert.IsFalse(w.AppendSample(3, default));
            Assert.IsFalse(w.AppendSample(-1, default));
            Assert.AreEqual(2, w.RejectedSamples);
            Assert.IsFalse(w.AppendFrame(0, Vec3.Zero, new Vec3[21], new Quat[22]));
            Assert.AreEqual(0, w.TotalSamples);
        }

        [Test]
        public void UnknownChunkTypesAreSkippedWithoutDamage()
        {
            byte[] clean = SessionWriter.ToBytes(SessionTestData.GoldenSession(), 4, 2);
            SessionReadResult cleanRead = SessionReader.Read(clean);
            // A future writer's chunk "XTRA" spliced in after META, with the later sequence numbers shifted.
            long at = cleanRead.Chunks[1].Offset;
            byte[] extra = ChunkBytes(0x41525458u, 1, new byte[] { 1, 2, 3, 4, 5 });
            var ms = new MemoryStream();
            ms.Write(clean, 0, (int)at);
            ms.Write(extra, 0, extra.Length);
            for (int i = 1; i < cleanRead.Chunks.Count; i++)
            {
                SessionChunkInfo c = cleanRead.Chunks[i];
                var payload = new byte[c.PayloadLength];
                Array.Copy(clean, c.Offset + 16, payload, 0, payload.Length);
                byte[] chunk = ChunkBytes(c.Type, c.Sequence + 1, payload);
                ms.Write(chunk, 0, chunk.Length);
            }
            SessionReadResult r = SessionReader.Read(ms.ToArray());
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            Assert.AreEqual(1, r.SkippedUnknownChunks);
            SessionAssert.SessionsEqual(cleanRead.Session, r.Session);
        }

        [Test]
        public void NewerMinorVersionIsRead()
        {
            byte[] b = SessionWriter.ToBytes(SessionTestData.GoldenSession());
            b[10] = 3;
            WriteU32(b, 12, Crc32.Compute(new ReadOnlySpan<byte>(b, 0, 12)));
            SessionReadResult r = SessionReader.Read(b);
            Assert.IsTrue(r.IsClean);
            Assert.AreEqual(3, r.MinorVersion);
        }

        [Test]
        public void NotASessionRaisesAClearMessage()
        {
            var e = Assert.Throws<SessionFormatException>(() => SessionReader.Read(System.Text.Encoding.ASCII.GetBytes("HIERARCHY\nROOT Hips\n")));
            StringAssert.Contains("not an .egosession", e.Message);
            Assert.Throws<SessionFormatException>(() => SessionReader.Read(new byte[0]));
            Assert.Throws<SessionFormatException>(() => SessionReader.Read(new byte[] { 0x45, 0x47, 0x4F }));
        }

        [Test]
        public void UnknownMajorVersionRaises()
        {
            byte[] b = SessionWriter.ToBytes(SessionTestData.GoldenSession());
            b[8] = 2;
            WriteU32(b, 12, Crc32.Compute(new ReadOnlySpan<byte>(b, 0, 12)));
            var e = Assert.Throws<SessionFormatException>(() => SessionReader.Read(b));
            StringAssert.Contains("2.0", e.Message);
        }

#if EGOMDM_DOTNET
        [Test]
        public void AppendingAllocatesNothing()
        {
            var stream = new MemoryStream(1 << 23);
            var w = new SessionWriter(stream, SessionTestData.GoldenMetadata(), 64, 8, leaveOpen: true);
            var joints = new Vec3[22];
            var rots = new Quat[22];
            // The first pass pays for JIT compilation (and on-stack replacement of the loop); the second is the steady state.
            RecordBurst(w, joints, rots);
            long before = GC.GetAllocatedBytesForCurrentThread();
            RecordBurst(w, joints, rots);
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;  // read before boxing Assert's arguments
            Assert.AreEqual(0L, allocated);
            Assert.AreEqual(10000, w.TotalSamples);
        }

        static void RecordBurst(SessionWriter w, Vec3[] joints, Quat[] rots)
        {
            var pose = new DevicePose(new Vec3(1, 2, 3), Quat.Identity, true, 0);
            for (int i = 0; i < 5000; i++)
            {
                pose.timestamp = i;
                w.AppendSample(i % 3, pose);
                if (i % 3 == 0) w.AppendFrame(i, Vec3.Zero, joints, rots);
                if (i % 500 == 0) w.Flush();
            }
        }
#endif

        internal static void WriteU32(byte[] b, int at, uint v)
        {
            b[at] = (byte)v; b[at + 1] = (byte)(v >> 8); b[at + 2] = (byte)(v >> 16); b[at + 3] = (byte)(v >> 24);
        }

        /// <summary>A chunk framed by hand from the spec's table, independent of the writer's code.</summary>
        internal static byte[] ChunkBytes(uint type, uint sequence, byte[] payload)
        {
            var c = new byte[20 + payload.Length];
            WriteU32(c, 0, 0x4B4E4843u);
            WriteU32(c, 4, type);
            WriteU32(c, 8, sequence);
            WriteU32(c, 12, (uint)payload.Length);
            Array.Copy(payload, 0, c, 16, payload.Length);
            WriteU32(c, 16 + payload.Length, Crc32.Compute(new ReadOnlySpan<byte>(c, 4, 12 + payload.Length)));
            return c;
        }
    }
}
