using System;
using System.IO;
using EgoMDM.Tests;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Tests/Golden/headless_poses.txt is what <see cref="HeadlessPoseGolden"/> produces now: the play-mode parity
    /// test holds the Unity runtime to it, so a stale file (another model, other prefab settings, a changed core)
    /// must fail here. EGOMDM_WRITE_GOLDEN=1 rewrites it instead.
    /// </summary>
    public class HeadlessPoseGoldenTests
    {
        /// <summary>ONNX Runtime's float results differ across CPUs (vector widths, thread splits) by rounding; the
        /// comparison of the same pipeline run again allows that and no more (m).</summary>
        const double Tolerance = 1e-5;

        [Test]
        public void TheCommittedHeadlessPosesAreWhatTheWriterProducesNow()
        {
            string fresh = HeadlessPoseGolden.Generate();
            string path = HeadlessPoseGolden.CommittedPath;
            if (Environment.GetEnvironmentVariable(HeadlessPoseGolden.WriteVariable) == "1")
            {
                File.WriteAllText(path, fresh);
                TestContext.WriteLine("rewrote " + path + " (" + fresh.Length + " characters)");
            }
            Assert.IsTrue(File.Exists(path), path + " is missing: run with " + HeadlessPoseGolden.WriteVariable + "=1");
            Assert.Less(new FileInfo(path).Length, 200_000, "the golden file stays small");

            string freshPath = Path.Combine(Path.GetTempPath(), "egomdm-" + Guid.NewGuid().ToString("N") + "-" + HeadlessPoseGolden.FileName);
            File.WriteAllText(freshPath, fresh);
            try
            {
                GoldenFile committed = GoldenFile.Load(path), now = GoldenFile.Load(freshPath);
                Assert.AreEqual(HeaderOf(File.ReadAllText(path)), HeaderOf(fresh),
                    "the header (session, model SHA-256, prefab settings): regenerate with " + HeadlessPoseGolden.WriteVariable + "=1");
                CollectionAssert.AreEquivalent(now.Keys, committed.Keys, "the keys");
                Assert.AreEqual(now.Get("times"), committed.Get("times"), "the evaluation times (exact)");
                Assert.AreEqual(now.Get("time_offset"), committed.Get("time_offset"));
                Assert.AreEqual(now.Get("display_delay"), committed.Get("display_delay"));
                int frames = (int)committed.Scalar("frames");
                Assert.AreEqual(HeadlessPoseGolden.Frames, frames);
                double worst = 0;
                for (int f = 0; f < frames; f++)
                {
                    double[] a = committed.Get("joints_" + f), b = now.Get("joints_" + f);
                    Assert.AreEqual(b.Length, a.Length, "joints_" + f);
                    for (int i = 0; i < a.Length; i++) worst = Math.Max(worst, Math.Abs(a[i] - b[i]));
                }
                Assert.That(worst, Is.LessThanOrEqualTo(Tolerance),
                    "the committed joints against the writer's now (m): regenerate with " + HeadlessPoseGolden.WriteVariable + "=1 if the change is meant");
            }
            finally { File.Delete(freshPath); }
        }

        [Test]
        public void ThePosesMoveAndStayOnTheBody()
        {
            // Guards the writer itself: a golden of rest poses or of a frozen tracker would make the parity test vacuous.
            GoldenFile g = GoldenFile.Load(HeadlessPoseGolden.CommittedPath);
            int frames = (int)g.Scalar("frames");
            double[] first = g.Get("joints_0"), last = g.Get("joints_" + (frames - 1));
            double moved = 0;
            for (int i = 0; i < first.Length; i += 3)
                moved = Math.Max(moved, Math.Sqrt(Sq(last[i] - first[i]) + Sq(last[i + 2] - first[i + 2])));
            Assert.Greater(moved, 0.1, "some joint moves more than 10 cm over the range (a walk)");
            // The largest joint move of each evaluation, over the range: a pose one evaluation late must fail the
            // parity test at most evaluations, not only at the start-up jump.
            var perTick = new double[frames - 1];
            for (int f = 1; f < frames; f++)
            {
                double[] a = g.Get("joints_" + (f - 1)), b = g.Get("joints_" + f);
                for (int i = 0; i < a.Length; i += 3)
                    perTick[f - 1] = Math.Max(perTick[f - 1], Math.Sqrt(Sq(b[i] - a[i]) + Sq(b[i + 1] - a[i + 1]) + Sq(b[i + 2] - a[i + 2])));
            }
            Array.Sort(perTick);
            Assert.Greater(perTick[perTick.Length / 2], 2 * ParityTolerance,
                "median largest joint move per evaluation (m): a pose one evaluation off fails the parity test");
            for (int f = 0; f < frames; f++)
            {
                double[] j = g.Get("joints_" + f);
                Assert.AreEqual(22 * 3, j.Length);
                foreach (double v in j) Assert.IsTrue(!double.IsNaN(v) && Math.Abs(v) < 100, "joints_" + f);
            }
        }

        /// <summary>The tolerance of Tests/Runtime/HeadlessParityTests.cs between the Unity runtime's joints and
        /// the golden's (m), restated: the test below shows it is far above what float32 rounding carries.</summary>
        const double ParityTolerance = 0.005;

        /// <summary>Relative error put on every network output: some 1700 float32 units in the last place, more than
        /// reordered sums give, about what approximate exp/tanh kernels give.</summary>
        const float RoundingError = 1e-4f;

        [Test]
        public void FloatRoundingInTheNetworksMovesTheJointsFarLessThanTheParityTolerance()
        {
            HeadlessPoseGolden.Run exact = HeadlessPoseGolden.Play();
            HeadlessPoseGolden.Run rounded = HeadlessPoseGolden.Play(m => { var n = new RoundingNoiseModel(m, m, RoundingError, 7); return (n, n); });
            double worst = 0;
            for (int i = 0; i < exact.joints.Length; i++) worst = Math.Max(worst, (exact.joints[i] - rounded.joints[i]).Length);
            TestContext.WriteLine($"worst joint move from a {RoundingError} relative error on every network output, over {HeadlessPoseGolden.Frames} evaluations: {worst * 1000:0.000} mm");
            Assert.Greater(worst, 0.0, "the rounding reaches the poses (else this measures nothing)");
            Assert.Less(worst, ParityTolerance / 5, "rounding keeps a five-fold margin under the parity tolerance");
        }

        [Test]
        public void ThePlayModeReaderReadsWhatTheWriterWrote()
        {
            var read = EgoMDM.Tests.Runtime.HeadlessPoses.Load(HeadlessPoseGolden.CommittedPath);
            HeadlessPoseGolden.Run run = HeadlessPoseGolden.Play();
            Assert.AreEqual(HeadlessPoseGolden.SessionFile, read.session);
            Assert.AreEqual(run.manifest.EncoderSha256, read.encoderSha256);
            Assert.AreEqual(run.manifest.DenoiserSha256, read.denoiserSha256);
            Assert.AreEqual(64, read.encoderSha256.Length);
            Assert.AreEqual(HeadlessPoseGolden.Frames, read.frames);
            Assert.AreEqual(HeadlessPoseGolden.TimeOffset, read.timeOffset);
            Assert.AreEqual(run.prefab.displayDelay, read.displayDelay);
            for (int f = 0; f < read.frames; f++)
            {
                Assert.AreEqual(run.times[f], read.times[f] + read.timeOffset, 1e-9, "time " + f);
                for (int j = 0; j < EgoMDM.Core.Skeleton.JointCount; j++)
                    Assert.Less((read.Joint(f, j) - run.joints[f * EgoMDM.Core.Skeleton.JointCount + j]).Length, Tolerance, "joint " + j + " at " + f);
            }
        }

        static double Sq(double v) => v * v;

        static string HeaderOf(string text)
        {
            var header = new System.Text.StringBuilder();
            foreach (string line in text.Split('\n'))
                if (line.StartsWith("#", StringComparison.Ordinal)) header.Append(line).Append('\n');
            return header.ToString();
        }
    }
}
