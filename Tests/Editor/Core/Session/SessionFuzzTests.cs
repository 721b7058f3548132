using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.Diagnostics;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Seeded random damage (truncations, bit flips, overwritten runs) and crafted hostile files (runs of fake chunk
    /// headers) against the reader's promises: it never throws (except for a destroyed magic), always ends, recovers
    /// exactly the chunks the damage did not touch, and its work stays linear in the file size.
    /// </summary>
    public class SessionFuzzTests
    {
        const int Cases = 4000;

        struct ChunkSpan { public long offset, end; public uint type; public int first, count; }

        static bool SameSample(DeviceSample a, DeviceSample b) =>
            a.device == b.device && a.pose.timestamp.Equals(b.pose.timestamp) && a.pose.position.Equals(b.pose.position)
            && a.pose.rotation.Equals(b.pose.rotation) && a.pose.isTracked == b.pose.isTracked;

        [Test]
        public void RandomDamageNeverCrashesAndRecoversEveryUntouchedChunk()
        {
            Session original = SessionTestData.GoldenSession(60, 9);
            byte[] clean = SessionWriter.ToBytes(original, 7, 2);
            SessionReadResult cleanRead = SessionReader.Read(clean);
            Assert.IsTrue(cleanRead.IsClean);
            var spans = new List<ChunkSpan>();
            int samples = 0, frames = 0;
            foreach (SessionChunkInfo c in cleanRead.Chunks)
            {
                var s = new ChunkSpan { offset = c.Offset, end = c.Offset + 20 + c.PayloadLength, type = c.Type };
                if (c.Type == SessionFormat.TypeDevices) { s.first = samples; s.count = (c.PayloadLength - 6) / 38; samples += s.count; }
                if (c.Type == SessionFormat.TypeBody) { s.first = frames; s.count = (c.PayloadLength - 6) / 636; frames += s.count; }
                spans.Add(s);
            }

            var rng = new Pcg32(20261213);
            var watch = Stopwatch.StartNew();
            int truncations = 0, flips = 0, runs = 0, refused = 0;
            var touched = new List<long>();
            for (int n = 0; n < Cases; n++)
            {
                byte[] data;
                touched.Clear();
                int mode = (int)(rng.NextUInt() % 3);
                if (mode == 0)
                {
                    int length = (int)(rng.NextUInt() % (uint)clean.Length);
                    data = new byte[length];
                    Array.Copy(clean, data, length);
                    touched.Add(length);  // everything from here on is gone
                    truncations++;
                }
                else
                {
                    data = (byte[])clean.Clone();
                    if (mode == 1)
                    {
                        int bits = 1 + (int)(rng.NextUInt() % 3);
                        for (int k = 0; k < bits; k++)
                        {
                            int bit = (int)(rng.NextUInt() % (uint)(data.Length * 8));
                            data[bit >> 3] ^= (byte)(1 << (bit & 7));
                            touched.Add(bit >> 3);
                        }
                        flips++;
                    }
                    else
                    {
                        int len = 1 + (int)(rng.NextUInt() % 64);
                        int at = (int)(rng.NextUInt() % (uint)(data.Length - len));
                        for (int k = 0; k < len; k++) { data[at + k] = (byte)rng.NextUInt(); touched.Add(at + k); }
                        runs++;
                    }
                }

                if (mode != 0)
                {
                    // A flip undone by a second one, or a byte overwritten by itself, is no damage.
                    touched.Clear();
                    for (int i = 0; i < data.Length; i++) if (data[i] != clean[i]) touched.Add(i);
                }
                SessionReadResult r;
                try { r = SessionReader.Read(data); }
                catch (SessionFormatException)
                {
                    // Allowed only when the magic itself is gone.
                    bool magicHit = data.Length < 8;
                    for (int i = 0; i < 8 && i < data.Length; i++) magicHit |= data[i] != clean[i];
                    Assert.IsTrue(magicHit, $"case {n}: refused a file whose magic is intact");
                    refused++;
                    continue;
                }

                bool damaged = data.Length != clean.Length || !((ReadOnlySpan<byte>)data).SequenceEqual(clean);
                Assert.AreEqual(damaged, !r.IsClean, $"case {n}: damage and findings disagree");
                var recovered = new HashSet<long>();
                foreach (SessionChunkInfo c in r.Chunks) recovered.Add(c.Offset);

                var expectedSamples = new List<DeviceSample>();
                int expectedFrames = 0;
                foreach (ChunkSpan s in spans)
                {
                    bool intact = true;
                    foreach (long t in touched)
                        intact &= mode == 0 ? s.end <= t : (t < s.offset || t >= s.end);
                    if (intact)
                    {
                        Assert.IsTrue(recovered.Contains(s.offset), $"case {n} (mode {mode}): intact chunk at {s.offset} not recovered");
                        if (s.type == SessionFormat.TypeDevices)
                            for (int i = 0; i < s.count; i++) expectedSamples.Add(original.samples[s.first + i]);
                        if (s.type == SessionFormat.TypeBody) expectedFrames += s.count;
                    }
                    else if (mode == 0 && s.offset < touched[0])
                        Assert.IsFalse(recovered.Contains(s.offset), $"case {n}: a cut chunk was reported as intact");
                }
                Assert.AreEqual(expectedSamples.Count, r.Session.samples.Length, $"case {n} (mode {mode}): sample count");
                // Plain comparisons first: an NUnit assertion per field would dominate the run time.
                for (int i = 0; i < expectedSamples.Count; i++)
                    if (!SameSample(expectedSamples[i], r.Session.samples[i]))
                        SessionAssert.SampleEqual(expectedSamples[i], r.Session.samples[i], $"case {n} sample {i}");
                Assert.AreEqual(expectedFrames, r.Session.FrameCount, $"case {n}: frame count");
                foreach (SessionDamage d in r.Damage)
                    Assert.IsTrue(d.Offset >= 0 && d.Offset <= data.Length && d.Length >= 0 && !string.IsNullOrEmpty(d.Message), $"case {n}: {d}");
            }
            watch.Stop();
            TestContext.WriteLine($"{Cases} cases ({truncations} truncations, {flips} bit flips, {runs} overwritten runs, {refused} refused) in {watch.ElapsedMilliseconds} ms");
            Assert.Less(watch.Elapsed.TotalSeconds, 30, "reading damaged files must stay fast");
        }

        // ------------------------------------------------------------------------------------------ crafted files

        const uint Sync = SessionFormat.ChunkSync;

        static void U32(byte[] b, int at, uint v) => BinaryPrimitives.WriteUInt32LittleEndian(new Span<byte>(b, at, 4), v);

        static byte[] Insert(byte[] data, int at, byte[] block)
        {
            var r = new byte[data.Length + block.Length];
            Array.Copy(data, r, at);
            Array.Copy(block, 0, r, at, block.Length);
            Array.Copy(data, at, r, at + block.Length, data.Length - at);
            return r;
        }

        /// <summary>
        /// The reader's work bound (session-format.md): one pass over the file plus at most two walks of 8 bytes per
        /// chunk check, one check per sync marker tried and at most two (the check, and the message of its failure)
        /// per chunk read in place. The quadratic reader hashed each candidate's whole claimed payload instead.
        /// </summary>
        static void AssertLinearWork(byte[] data, SessionReadResult r, string what)
        {
            SessionReadStatistics s = r.Statistics;
            TestContext.WriteLine($"{what}: {data.Length} bytes, {s}");
            Assert.LessOrEqual(s.ChunkChecks, s.SyncCandidates + 2L * (r.Chunks.Count + r.Damage.Count), what + ": chunk checks");
            Assert.LessOrEqual(s.SyncCandidates, data.Length / 4 + 1, what + ": sync markers cannot overlap");
            Assert.LessOrEqual(s.BytesChecksummed, data.Length + 16L * s.ChunkChecks, what + ": bytes checksummed");
            Assert.LessOrEqual(s.BytesChecksummed, 5L * data.Length, what + ": bytes checksummed per byte of file");
        }

        static byte[] CleanGolden(out SessionReadResult read)
        {
            byte[] b = SessionWriter.ToBytes(SessionTestData.GoldenSession(40, 6), 4, 2);
            read = SessionReader.Read(b);
            Assert.IsTrue(read.IsClean);
            return b;
        }

        static void AssertEveryChunkRecovered(SessionReadResult clean, SessionReadResult r, long shift, long after, string what)
        {
            Assert.AreEqual(clean.Chunks.Count, r.Chunks.Count, what + ": chunks recovered");
            for (int i = 0; i < clean.Chunks.Count; i++)
            {
                long expected = clean.Chunks[i].Offset + (clean.Chunks[i].Offset >= after ? shift : 0);
                Assert.AreEqual(expected, r.Chunks[i].Offset, what + ": chunk " + i);
            }
            Assert.AreEqual(clean.Session.samples.Length, r.Session.samples.Length, what + ": samples");
            for (int i = 0; i < r.Session.samples.Length; i++)
                if (!SameSample(clean.Session.samples[i], r.Session.samples[i]))
                    SessionAssert.SampleEqual(clean.Session.samples[i], r.Session.samples[i], what + ": sample " + i);
            Assert.AreEqual(clean.Session.FrameCount, r.Session.FrameCount, what + ": frames");
        }

        /// <summary>Fake DEVS headers back to back, each claiming a payload that ends inside the file (so its CRC is checked) and fails.</summary>
        static byte[] LongFakeHeaders(int count, int fileLength, int at)
        {
            var block = new byte[count * 16];
            for (int k = 0; k < count; k++)
            {
                int p = k * 16;
                U32(block, p, Sync);
                U32(block, p + 4, SessionFormat.TypeDevices);
                U32(block, p + 8, 1);
                U32(block, p + 12, (uint)(fileLength - (at + p) - 20 - (k % 37)));
            }
            return block;
        }

        [Test]
        public void ValidChunkHiddenAfterThousandsOfFakeHeadersIsFound()
        {
            byte[] clean = CleanGolden(out SessionReadResult cleanRead);
            const int Fakes = 4000;
            int at = (int)cleanRead.Chunks[1].Offset;  // between META and the first DEVS
            byte[] data = Insert(clean, at, LongFakeHeaders(Fakes, clean.Length + Fakes * 16, at));
            SessionReadResult r = SessionReader.Read(data);
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.CrcMismatch, r.Damage[0].Kind);
            Assert.AreEqual(at, r.Damage[0].Offset);
            Assert.AreEqual(Fakes * 16, r.Damage[0].Length, "skipped exactly the fakes");
            AssertEveryChunkRecovered(cleanRead, r, Fakes * 16, at, "hidden chunk");
            AssertLinearWork(data, r, "4000 fake headers");
            Assert.Greater(r.Statistics.SyncCandidates, Fakes - 2);
        }

        [Test]
        public void FakeHeadersBetweenEveryRealChunkAreSkippedOneByOne()
        {
            // Each fake fails where a chunk is expected and claims most of the file: hashing its claimed payload
            // would make the read quadratic even though every resync is short.
            byte[] clean = CleanGolden(out SessionReadResult cleanRead);
            int n = cleanRead.Chunks.Count;
            int length = clean.Length + 16 * (n - 1);
            var data = new List<byte>();
            for (int i = 0; i < n; i++)
            {
                SessionChunkInfo c = cleanRead.Chunks[i];
                if (i > 0) data.AddRange(LongFakeHeaders(1, length, data.Count));
                for (long k = c.Offset == 16 ? 0 : c.Offset; k < c.Offset + 20 + c.PayloadLength; k++) data.Add(clean[k]);
            }
            byte[] bytes = data.ToArray();
            Assert.AreEqual(length, bytes.Length);
            SessionReadResult r = SessionReader.Read(bytes);
            Assert.AreEqual(n - 1, r.Damage.Count);
            foreach (SessionDamage d in r.Damage)
            {
                Assert.AreEqual(SessionDamageKind.CrcMismatch, d.Kind, d.ToString());
                Assert.AreEqual(16, d.Length, d.ToString());
            }
            Assert.AreEqual(n, r.Chunks.Count);
            Assert.AreEqual(cleanRead.Session.samples.Length, r.Session.samples.Length);
            AssertLinearWork(bytes, r, "a fake before every chunk");
        }

        [Test]
        public void RunOfBareChunkMagicsIsSkipped()
        {
            byte[] clean = CleanGolden(out SessionReadResult cleanRead);
            var block = new byte[4 * 20000];
            for (int p = 0; p < block.Length; p += 4) U32(block, p, Sync);  // every length field reads "CHNK": too long
            int at = (int)cleanRead.Chunks[3].Offset;
            SessionReadResult r = SessionReader.Read(Insert(clean, at, block));
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.BadLength, r.Damage[0].Kind);
            Assert.AreEqual(block.Length, r.Damage[0].Length);
            AssertEveryChunkRecovered(cleanRead, r, block.Length, at, "magic run");
            AssertLinearWork(Insert(clean, at, block), r, "run of magics");
        }

        [Test]
        public void LengthsPointingPastTheEndAreSkipped()
        {
            byte[] clean = CleanGolden(out SessionReadResult cleanRead);
            var block = new byte[16 * 3000];
            for (int p = 0; p < block.Length; p += 16)
            {
                U32(block, p, Sync);
                U32(block, p + 4, SessionFormat.TypeBody);
                U32(block, p + 8, 7);
                U32(block, p + 12, (uint)(SessionFormat.MaxPayloadLength - p));  // under the limit, past the file's end
            }
            int at = (int)cleanRead.Chunks[5].Offset;
            byte[] data = Insert(clean, at, block);
            SessionReadResult r = SessionReader.Read(data);
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.TruncatedChunk, r.Damage[0].Kind);
            Assert.AreEqual(block.Length, r.Damage[0].Length);
            AssertEveryChunkRecovered(cleanRead, r, block.Length, at, "lengths past the end");
            AssertLinearWork(data, r, "lengths past the end");
        }

        [Test]
        public void OverlappingHeadersAreSkipped()
        {
            // "CHNK" and a small length in turn: a header starts every 8 bytes, its type field the previous one's
            // length, its sequence field the next one's sync marker; each has its payload and CRC inside the file.
            byte[] clean = CleanGolden(out SessionReadResult cleanRead);
            var block = new byte[8 * 10000];
            for (int p = 0; p < block.Length; p += 8)
            {
                U32(block, p, Sync);
                U32(block, p + 4, 24 + (uint)(p % 40));
            }
            int at = (int)cleanRead.Chunks[2].Offset;
            byte[] data = Insert(clean, at, block);
            SessionReadResult r = SessionReader.Read(data);
            Assert.AreEqual(1, r.Damage.Count, string.Join("; ", r.Damage));
            Assert.AreEqual(SessionDamageKind.CrcMismatch, r.Damage[0].Kind);
            Assert.AreEqual(block.Length, r.Damage[0].Length);
            AssertEveryChunkRecovered(cleanRead, r, block.Length, at, "overlapping headers");
            AssertLinearWork(data, r, "overlapping headers");
            Assert.GreaterOrEqual(r.Statistics.ChunkChecks, block.Length / 8 - 2, "every fake reached its CRC check");
        }

        [Test]
        public void WorkPerByteDoesNotGrowWithTheFileSize()
        {
            // The report's case: a file of nothing but fake headers with bad CRCs, at 64 KB and 256 KB. Before, the
            // bytes hashed grew with the square of the size (0.6 s and 4.5 s).
            double perByteSmall = 0;
            foreach (int size in new[] { 64 << 10, 256 << 10 })
            {
                byte[] head = SessionWriter.ToBytes(new Session { metadata = SessionMetadata.ForHeadAndControllers(72f), samples = new DeviceSample[0] });
                int keep = head.Length - 28;  // header and META, no END
                var data = new byte[size];
                Array.Copy(head, data, keep);
                byte[] fakes = LongFakeHeaders((size - keep) / 16, size, keep);
                Array.Copy(fakes, 0, data, keep, fakes.Length);
                SessionReadResult r = SessionReader.Read(data);
                Assert.AreEqual(SessionDamageKind.CrcMismatch, r.Damage[0].Kind);
                AssertLinearWork(data, r, size + " bytes of fakes");
                double perByte = r.Statistics.BytesChecksummed / (double)size;
                if (perByteSmall == 0) perByteSmall = perByte;
                else Assert.Less(perByte, perByteSmall * 1.1, "bytes checksummed per byte of file");
            }
        }

        [Test]
        public void CutAtEveryByteLosesAtMostTheChunkBeingWritten()
        {
            // A crash at any moment: every chunk complete before the cut is recovered with its content, the
            // chunk the cut falls in is the only one lost, and nothing after the cut is invented.
            Session original = SessionTestData.GoldenSession(10, 3);
            byte[] clean = SessionWriter.ToBytes(original, 4, 2);
            SessionReadResult full = SessionReader.Read(clean);
            for (int cut = SessionFormat.Magic.Length; cut < clean.Length; cut++)
            {
                var data = new byte[cut];
                Array.Copy(clean, data, cut);
                SessionReadResult r = SessionReader.Read(data);
                int complete = 0, samples = 0, frames = 0;
                foreach (SessionChunkInfo c in full.Chunks)
                {
                    if (c.Offset + 20 + c.PayloadLength > cut) break;
                    complete++;
                    if (c.Type == SessionFormat.TypeDevices) samples += (c.PayloadLength - 6) / 38;
                    if (c.Type == SessionFormat.TypeBody) frames += (c.PayloadLength - 6) / 636;
                }
                Assert.AreEqual(complete, r.Chunks.Count, "cut at " + cut);
                for (int i = 0; i < complete; i++) Assert.AreEqual(full.Chunks[i].Offset, r.Chunks[i].Offset, "cut at " + cut);
                Assert.AreEqual(samples, r.Session.samples.Length, "cut at " + cut);
                for (int i = 0; i < samples; i++)
                    if (!SameSample(original.samples[i], r.Session.samples[i]))
                        SessionAssert.SampleEqual(original.samples[i], r.Session.samples[i], $"cut at {cut}, sample {i}");
                Assert.AreEqual(frames, r.Session.FrameCount, "cut at " + cut);
                foreach (SessionDamage d in r.Damage)
                    Assert.IsTrue(d.Kind == SessionDamageKind.TruncatedChunk || d.Kind == SessionDamageKind.MissingEnd
                        || d.Kind == SessionDamageKind.HeaderCorrupt || d.Kind == SessionDamageKind.MissingMetadata, $"cut at {cut}: {d}");
            }
        }
    }
}
