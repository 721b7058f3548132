using System;
using System.Collections.Generic;
using System.Diagnostics;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Seeded random damage (truncations, bit flips, overwritten runs) against the reader's promises: it never
    /// throws (except for a destroyed magic), always ends, and recovers exactly the chunks the damage did not touch.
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
    }
}
