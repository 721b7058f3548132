using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SessionDamageTests
    {
        static byte[] Clean(out SessionReadResult read)
        {
            byte[] b = SessionWriter.ToBytes(SessionTestData.GoldenSession(), SessionTestData.GoldenSamplesPerChunk, SessionTestData.GoldenFramesPerChunk);
            read = SessionReader.Read(b);
            Assert.IsTrue(read.IsClean);
            return b;
        }

        static List<SessionDamageKind> Kinds(SessionReadResult r)
        {
            var k = new List<SessionDamageKind>();
            foreach (SessionDamage d in r.Damage) k.Add(d.Kind);
            return k;
        }

        static byte[] Slice(byte[] b, int length)
        {
            var s = new byte[length];
            Array.Copy(b, s, length);
            return s;
        }

        [Test]
        public void CrashInsideADeviceChunkLosesOnlyThatChunk()
        {
            byte[] b = Clean(out SessionReadResult clean);
            SessionChunkInfo third = clean.Chunks[3];  // DEVS #3: samples 8, 9
            SessionReadResult r = SessionReader.Read(Slice(b, (int)third.Offset + 30));
            CollectionAssert.AreEqual(new[] { SessionDamageKind.TruncatedChunk, SessionDamageKind.MissingEnd }, Kinds(r));
            Assert.AreEqual(third.Offset, r.Damage[0].Offset);
            Assert.AreEqual(3, r.Damage[0].Sequence);
            Assert.AreEqual(30, r.Damage[0].Length);
            StringAssert.Contains("DEVS #3", r.Damage[0].Message);
            Assert.AreEqual(8, r.Session.samples.Length);
            for (int i = 0; i < 8; i++) SessionAssert.SampleEqual(SessionTestData.Sample(i), r.Session.samples[i], "sample " + i);
            SessionAssert.MetadataEqual(clean.Session.metadata, r.Session.metadata);
        }

        [Test]
        public void CrashInsideAChunkHeader()
        {
            byte[] b = Clean(out SessionReadResult clean);
            for (int extra = 1; extra < 16; extra++)
            {
                SessionReadResult r = SessionReader.Read(Slice(b, (int)clean.Chunks[2].Offset + extra));
                Assert.AreEqual(SessionDamageKind.TruncatedChunk, r.Damage[0].Kind, "cut " + extra);
                Assert.AreEqual(4, r.Session.samples.Length);
            }
        }

        [Test]
        public void FlippedBitDropsOneChunkAndTheRestIsRecovered()
        {
            byte[] b = Clean(out SessionReadResult clean);
            SessionChunkInfo second = clean.Chunks[2];  // DEVS #2: samples 4..7
            b[second.Offset + 16 + 6 + 40] ^= 0x10;
            SessionReadResult r = SessionReader.Read(b);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.CrcMismatch, SessionDamageKind.CountMismatch }, Kinds(r));
            Assert.AreEqual(second.Offset, r.Damage[0].Offset);
            Assert.AreEqual(2, r.Damage[0].Sequence);
            Assert.AreEqual(20 + second.PayloadLength, r.Damage[0].Length, "skipped exactly the damaged chunk");
            Assert.AreEqual(6, r.Session.samples.Length);
            int[] kept = { 0, 1, 2, 3, 8, 9 };
            for (int k = 0; k < kept.Length; k++) SessionAssert.SampleEqual(SessionTestData.Sample(kept[k]), r.Session.samples[k], "sample " + kept[k]);
            Assert.AreEqual(3, r.Session.FrameCount);
        }

        [Test]
        public void CorruptLengthFieldResynchronises()
        {
            byte[] b = Clean(out SessionReadResult clean);
            SessionChunkInfo body = clean.Chunks[4];
            b[body.Offset + 15] = 0x7F;  // length over 16 MiB
            SessionReadResult r = SessionReader.Read(b);
            Assert.AreEqual(SessionDamageKind.BadLength, r.Damage[0].Kind);
            Assert.AreEqual(1, r.Session.FrameCount);
            SessionAssert.FramesEqual(clean.Session, 2, r.Session, 0, 1);
            Assert.AreEqual(10, r.Session.samples.Length);
        }

        [Test]
        public void GarbageBetweenChunksIsSkipped()
        {
            byte[] b = Clean(out SessionReadResult clean);
            int at = (int)clean.Chunks[2].Offset;
            var g = new byte[b.Length + 13];
            Array.Copy(b, g, at);
            for (int i = 0; i < 13; i++) g[at + i] = (byte)(0xA0 + i);
            Array.Copy(b, at, g, at + 13, b.Length - at);
            SessionReadResult r = SessionReader.Read(g);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.BadSync }, Kinds(r));
            Assert.AreEqual(at, r.Damage[0].Offset);
            Assert.AreEqual(13, r.Damage[0].Length);
            SessionAssert.SessionsEqual(clean.Session, r.Session);
        }

        [Test]
        public void LostMetadataFallsBackToDefaults()
        {
            byte[] b = Clean(out SessionReadResult clean);
            b[clean.Chunks[0].Offset + 20] ^= 1;
            SessionReadResult r = SessionReader.Read(b);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.CrcMismatch, SessionDamageKind.MissingMetadata }, Kinds(r));
            Assert.AreEqual(3, r.Session.metadata.devices.Count);
            Assert.AreEqual("head", r.Session.metadata.devices[0].name);
            Assert.IsNull(r.Session.metadata.restOffsets);
            Assert.AreEqual(10, r.Session.samples.Length);
        }

        [Test]
        public void CorruptHeaderIsReportedAndTheBodyStillRead()
        {
            byte[] b = Clean(out SessionReadResult clean);
            b[9] ^= 0x40;  // major version bits, so the header CRC fails
            SessionReadResult r = SessionReader.Read(b);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.HeaderCorrupt }, Kinds(r));
            SessionAssert.SessionsEqual(clean.Session, r.Session);
            SessionReadResult cut = SessionReader.Read(Slice(b, 11));
            CollectionAssert.AreEqual(new[] { SessionDamageKind.HeaderCorrupt, SessionDamageKind.MissingMetadata, SessionDamageKind.MissingEnd }, Kinds(cut));
        }

        [Test]
        public void TrailingBytesAfterEndAreReported()
        {
            byte[] b = Clean(out SessionReadResult clean);
            var t = new byte[b.Length + 5];
            Array.Copy(b, t, b.Length);
            SessionReadResult r = SessionReader.Read(t);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.TrailingData }, Kinds(r));
            Assert.AreEqual(b.Length, r.Damage[0].Offset);
            Assert.AreEqual(5, r.Damage[0].Length);
        }

        [Test]
        public void MalformedRecordTableDropsTheChunk()
        {
            byte[] b = Clean(out SessionReadResult clean);
            int at = (int)clean.Chunks[1].Offset;
            var payload = new byte[clean.Chunks[1].PayloadLength];
            Array.Copy(b, at + 16, payload, 0, payload.Length);
            payload[0] = 5;  // claims 5 records where 4 are
            byte[] bad = SessionRoundTripTests.ChunkBytes(SessionFormat.TypeDevices, 1, payload);
            Array.Copy(bad, 0, b, at, bad.Length);
            SessionReadResult r = SessionReader.Read(b);
            Assert.AreEqual(SessionDamageKind.MalformedPayload, r.Damage[0].Kind);
            StringAssert.Contains("5 records", r.Damage[0].Message);
            Assert.AreEqual(6, r.Session.samples.Length);
        }

        [Test]
        public void DeviceIdBeyondTheMetadataIsMalformed()
        {
            byte[] b = Clean(out SessionReadResult clean);
            int at = (int)clean.Chunks[1].Offset;
            var payload = new byte[clean.Chunks[1].PayloadLength];
            Array.Copy(b, at + 16, payload, 0, payload.Length);
            payload[6 + 38] = 3;
            Array.Copy(SessionRoundTripTests.ChunkBytes(SessionFormat.TypeDevices, 1, payload), 0, b, at, payload.Length + 20);
            SessionReadResult r = SessionReader.Read(b);
            Assert.AreEqual(SessionDamageKind.MalformedPayload, r.Damage[0].Kind);
            StringAssert.Contains("device 3", r.Damage[0].Message);
        }

        [Test]
        public void NonFiniteValuesGetTheDocumentedFallback()
        {
            Session s = SessionTestData.GoldenSession(4, 2);
            s.samples[0].pose.position = new Vec3(float.NaN, 0, 0);
            s.samples[1].pose.rotation = new Quat(0, float.PositiveInfinity, 0, 1);
            s.samples[2].pose.timestamp = double.NaN;
            s.jointPositions[22 + 5] = new Vec3(0, float.NaN, 0);
            SessionReadResult r = SessionReader.Read(SessionWriter.ToBytes(s));
            CollectionAssert.AreEqual(new[] { SessionDamageKind.InvalidValues, SessionDamageKind.InvalidValues }, Kinds(r));
            Assert.AreEqual(3, r.Session.samples.Length);
            Assert.AreEqual(Vec3.Zero, r.Session.samples[0].pose.position);
            Assert.IsFalse(r.Session.samples[0].pose.isTracked);
            Assert.AreEqual(Quat.Identity, r.Session.samples[1].pose.rotation);
            Assert.AreEqual(1, r.Session.FrameCount);
            foreach (DeviceSample d in r.Session.samples) Assert.IsTrue(d.pose.position.IsFinite && d.pose.rotation.IsFinite);
        }

        [Test]
        public void MissingChunkBetweenIntactOnesIsASequenceGap()
        {
            byte[] b = Clean(out SessionReadResult clean);
            // Remove DEVS #2 cleanly (as if never written): the gap in sequence numbers reveals the loss.
            SessionChunkInfo c = clean.Chunks[2];
            int size = 20 + c.PayloadLength;
            var g = new byte[b.Length - size];
            Array.Copy(b, g, (int)c.Offset);
            Array.Copy(b, (int)c.Offset + size, g, (int)c.Offset, b.Length - (int)c.Offset - size);
            SessionReadResult r = SessionReader.Read(g);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.SequenceGap, SessionDamageKind.CountMismatch }, Kinds(r));
            Assert.AreEqual(3, r.Damage[0].Sequence);
            StringAssert.Contains("2..2 lost", r.Damage[0].Message);
        }

        [Test]
        public void OutOfBoundsValuesAreDroppedAndCounted()
        {
            Session s = SessionTestData.GoldenSession(10, 3);
            s.samples[1].pose.position = new Vec3(0, 1e30f, 0);
            s.samples[2].pose.position = new Vec3(-1.5e4f, 0, 0);
            s.samples[3].pose.timestamp = 1e8;
            s.samples[5].pose.timestamp = -2e7;
            // On the bounds themselves: kept.
            s.samples[6].pose.position = new Vec3(SessionFormat.MaxAbsPosition, -SessionFormat.MaxAbsPosition, 0);
            s.samples[7].pose.timestamp = SessionFormat.MaxAbsTimestamp;
            s.jointPositions[22 + 5] = new Vec3(0, 0, 2e4f);
            s.frameTimes[2] = -1e9;
            SessionReadResult r = SessionReader.Read(SessionWriter.ToBytes(s, 4, 2));
            CollectionAssert.AreEqual(new[] { SessionDamageKind.InvalidValues, SessionDamageKind.InvalidValues,
                SessionDamageKind.InvalidValues, SessionDamageKind.InvalidValues }, Kinds(r), string.Join("; ", r.Damage));
            long samplesLost = 0, framesLost = 0;
            foreach (SessionDamage d in r.Damage)
            {
                StringAssert.Contains("out of bounds dropped", d.Message);
                samplesLost += d.LostSamples;
                framesLost += d.LostFrames;
            }
            Assert.AreEqual(4, samplesLost);
            Assert.AreEqual(2, framesLost);
            int[] kept = { 0, 4, 6, 7, 8, 9 };
            Assert.AreEqual(kept.Length, r.Session.samples.Length);
            for (int k = 0; k < kept.Length; k++) SessionAssert.SampleEqual(s.samples[kept[k]], r.Session.samples[k], "sample " + kept[k]);
            Assert.AreEqual(1, r.Session.FrameCount);
            Assert.AreEqual(s.frameTimes[0], r.Session.frameTimes[0]);
        }

        [Test]
        public void FindingsSayWhatWasLostAndWhen()
        {
            byte[] b = Clean(out SessionReadResult clean);
            SessionChunkInfo devs = clean.Chunks[2];  // DEVS #2: samples 4..7
            b[devs.Offset + 16 + 6 + 40] ^= 0x10;
            SessionReadResult r = SessionReader.Read(b);
            SessionDamage crc = r.Damage[0];
            Assert.AreEqual(SessionDamageKind.CrcMismatch, crc.Kind);
            Assert.AreEqual(SessionFormat.TypeDevices, crc.ChunkType);
            Assert.AreEqual(4, crc.LostSamples);
            Assert.AreEqual(0, crc.LostFrames);
            Assert.AreEqual(SessionTestData.Sample(3).pose.timestamp, crc.LostFrom, "last sample before the loss");
            Assert.AreEqual(SessionTestData.Sample(8).pose.timestamp, crc.LostTo, "first sample after it");
            SessionDamage counts = r.Damage[1];
            Assert.AreEqual(SessionDamageKind.CountMismatch, counts.Kind);
            Assert.AreEqual(4, counts.LostSamples);
            Assert.AreEqual(0, counts.LostFrames);
            Assert.IsTrue(double.IsNaN(counts.LostFrom));

            // A crash inside the second BODY chunk (frame 2): one frame, after the frame at 1/60 s, nothing after.
            SessionChunkInfo body = clean.Chunks[5];
            SessionReadResult cut = SessionReader.Read(Slice(b, (int)body.Offset + 100));
            SessionDamage t = cut.Damage[cut.Damage.Count - 2];
            Assert.AreEqual(SessionDamageKind.TruncatedChunk, t.Kind);
            Assert.AreEqual(SessionFormat.TypeBody, t.ChunkType);
            Assert.AreEqual(1, t.LostFrames);
            Assert.AreEqual(SessionTestData.FrameTime(1), t.LostFrom);
            Assert.IsTrue(double.IsNaN(t.LostTo));
            SessionDamage end = cut.Damage[cut.Damage.Count - 1];
            Assert.AreEqual(SessionDamageKind.MissingEnd, end.Kind);
            Assert.AreEqual(SessionTestData.Sample(9).pose.timestamp, end.LostFrom, "the recording is known up to its last sample");

            // Garbage where a chunk should start: nothing is known of what it replaced.
            byte[] fresh = Clean(out _);
            fresh[clean.Chunks[1].Offset] ^= 0xFF;  // DEVS #1, samples 0..3
            SessionReadResult g = SessionReader.Read(fresh);
            Assert.AreEqual(SessionDamageKind.BadSync, g.Damage[0].Kind);
            Assert.AreEqual(0u, g.Damage[0].ChunkType);
            Assert.AreEqual(-1, g.Damage[0].LostSamples);
            Assert.IsTrue(double.IsNaN(g.Damage[0].LostFrom), "nothing recovered before it");
            Assert.AreEqual(SessionTestData.Sample(4).pose.timestamp, g.Damage[0].LostTo);
        }
    }
}
