using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class MaskGeneratorTests
    {
        [Test]
        public void HundredThousandWindowsFollowTheSeedsDistribution()
        {
            const int draws = 100000, n = MaskGenerator.WindowLength;
            var rng = new Pcg32(2024);
            int both = 0, none = 0, segments = 0;
            double sum = 0, sum2 = 0;
            int lengths = 0;
            for (int d = 0; d < draws; d++)
            {
                MaskWindow w = MaskGenerator.Draw(ref rng, n);
                if (w.mode == MaskMode.Both) both++;
                else if (w.mode == MaskMode.None) none++;
                else
                {
                    segments++;
                    foreach (var (start, len) in new[] { (w.leftStart, w.leftLength), (w.rightStart, w.rightLength) })
                    {
                        Assert.That(len, Is.InRange(1, n));
                        Assert.That(start, Is.InRange(0, n - len));
                        sum += len; sum2 += (double)len * len; lengths++;
                    }
                }
            }
            // Binomial standard error sqrt(p(1-p)/N) <= 0.0016; allow 5 of them.
            Assert.That(both / (double)draws, Is.EqualTo(0.1).Within(0.005));
            Assert.That(none / (double)draws, Is.EqualTo(0.6).Within(0.008));
            Assert.That(segments / (double)draws, Is.EqualTo(0.3).Within(0.008));
            double mean = sum / lengths, sd = Math.Sqrt(sum2 / lengths - mean * mean);
            // ~60,000 lengths: standard error 0.04 on the mean, 0.03 on the sd (rounding adds 1/12 to the variance).
            Assert.That(mean, Is.EqualTo(30.0).Within(0.2));
            Assert.That(sd, Is.EqualTo(10.0).Within(0.15));
        }

        [Test]
        public void SegmentDrawsConsumeTheStreamInTheDocumentedOrder()
        {
            // Find a seed whose first window is a segment window, then replay the draws by hand.
            for (ulong seed = 0; seed < 200; seed++)
            {
                var rng = new Pcg32(seed);
                MaskWindow w = MaskGenerator.Draw(ref rng, 120);
                if (w.mode != MaskMode.Segments) continue;
                var replay = new Pcg32(seed);
                double u = replay.NextDouble();
                Assert.That(u, Is.GreaterThanOrEqualTo(0.7));
                int leftLen = (int)Math.Max(1, Math.Min(120, Math.Floor(30 + 10 * replay.NextGaussian() + 0.5)));
                int leftStart = (int)Math.Floor(replay.NextDouble() * (120 - leftLen + 1));
                int rightLen = (int)Math.Max(1, Math.Min(120, Math.Floor(30 + 10 * replay.NextGaussian() + 0.5)));
                int rightStart = (int)Math.Floor(replay.NextDouble() * (120 - rightLen + 1));
                Assert.That((w.leftStart, w.leftLength, w.rightStart, w.rightLength),
                    Is.EqualTo((leftStart, leftLen, rightStart, rightLen)));
                Assert.That(rng.State, Is.EqualTo(replay.State));
                return;
            }
            Assert.Fail("no segment window among 200 seeds");
        }

        [Test]
        public void FilledMaskMarksExactlyTheSegmentAsUntracked()
        {
            var w = new MaskWindow { mode = MaskMode.Segments, frames = 10, leftStart = 2, leftLength = 3, rightStart = 9, rightLength = 1 };
            Span<byte> left = stackalloc byte[10], right = stackalloc byte[10];
            MaskGenerator.Fill(w, left, right);
            Assert.That(left.ToArray(), Is.EqualTo(new byte[] { 1, 1, 0, 0, 0, 1, 1, 1, 1, 1 }));
            Assert.That(right.ToArray(), Is.EqualTo(new byte[] { 1, 1, 1, 1, 1, 1, 1, 1, 1, 0 }));
            var both = new MaskWindow { mode = MaskMode.Both, frames = 3 };
            bool[] bl = new bool[3], br = new bool[3];
            MaskGenerator.Fill(both, bl, br);
            Assert.That(bl, Is.EqualTo(new[] { false, false, false }));
            Assert.That(br, Is.EqualTo(new[] { false, false, false }));
        }

        [Test]
        public void BooleanMasksAreTheByteMasksAsTrackedFlags()
        {
            const int total = 600;
            byte[] left = new byte[total], right = new byte[total];
            bool[] bl = new bool[total], br = new bool[total];
            var a = new Pcg32(11);
            var b = new Pcg32(11);
            Assert.That(MaskGenerator.DrawSequence(ref b, bl, br), Is.EqualTo(MaskGenerator.DrawSequence(ref a, left, right)));
            Assert.That(b.State, Is.EqualTo(a.State));
            int masked = 0;
            for (int i = 0; i < total; i++)
            {
                Assert.That(bl[i], Is.EqualTo(left[i] == 1), $"left {i}");
                Assert.That(br[i], Is.EqualTo(right[i] == 1), $"right {i}");
                masked += (left[i] == 0 ? 1 : 0) + (right[i] == 0 ? 1 : 0);
            }
            Assert.That(masked, Is.GreaterThan(0), "seed 11 should mask something in 5 windows");
        }

        [Test]
        public void LongSequenceIsMaskedInWindowsOf120FromOneStream()
        {
            const int total = 250;
            byte[] left = new byte[total], right = new byte[total];
            var rng = new Pcg32(5);
            Assert.That(MaskGenerator.DrawSequence(ref rng, left, right), Is.EqualTo(3));
            var replay = new Pcg32(5);
            int[] sizes = { 120, 120, 10 };
            int offset = 0;
            byte[] l = new byte[120], r = new byte[120];
            foreach (int size in sizes)
            {
                MaskWindow w = MaskGenerator.Draw(ref replay, size);
                MaskGenerator.Fill(w, l, r);
                for (int i = 0; i < size; i++)
                {
                    Assert.That(left[offset + i], Is.EqualTo(l[i]));
                    Assert.That(right[offset + i], Is.EqualTo(r[i]));
                }
                offset += size;
            }
            Assert.That(rng.State, Is.EqualTo(replay.State));
        }

        [Test]
        public void ShortWindowsClampTheSegmentToTheWindow()
        {
            var rng = new Pcg32(11);
            for (int d = 0; d < 2000; d++)
            {
                MaskWindow w = MaskGenerator.Draw(ref rng, 3);
                if (w.mode != MaskMode.Segments) continue;
                Assert.That(w.leftLength, Is.InRange(1, 3));
                Assert.That(w.leftStart + w.leftLength, Is.LessThanOrEqualTo(3));
            }
            MaskWindow empty = MaskGenerator.Draw(ref rng, 0);
            Assert.That(empty.mode, Is.EqualTo(MaskMode.None));
        }

        [Test, Category("Golden")]
        public void MatchesTrainerGoldenMasks()
        {
            var golden = GoldenFile.Load("masking.txt");
            int count = 0;
            foreach (string key in golden.Keys)
            {
                // seed_<s>_n_<n>
                string[] parts = key.Split('_');
                if (parts.Length != 4 || parts[0] != "seed" || parts[2] != "n") continue;
                ulong seed = ulong.Parse(parts[1]);
                int n = int.Parse(parts[3]);
                double[] expected = golden.Get(key);
                Assert.That(expected.Length, Is.EqualTo(2 * n), key);
                var rng = new Pcg32(seed);
                byte[] left = new byte[n], right = new byte[n];
                MaskGenerator.DrawWindow(ref rng, left, right);
                for (int i = 0; i < n; i++)
                {
                    Assert.That((double)left[i], Is.EqualTo(expected[i]), key + " left " + i);
                    Assert.That((double)right[i], Is.EqualTo(expected[n + i]), key + " right " + i);
                }
                count++;
            }
            Assert.That(count, Is.GreaterThan(0), "masking.txt holds no seed_<s>_n_<n> key");
        }
    }
}
