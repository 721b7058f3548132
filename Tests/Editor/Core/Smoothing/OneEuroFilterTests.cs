using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The One Euro filter against closed forms of a first-order low-pass, and against the trainer's
    /// mirror (Tests/Golden/filter.txt).</summary>
    public class OneEuroFilterTests
    {
        const float Dt = 1f / 60f;

        // The low-pass factor written out independently, in double: tau = 1 / (2 pi fc), a = 1 / (1 + tau / dt).
        static double A(double cutoff, double dt) => 1.0 / (1.0 + 1.0 / (2.0 * Math.PI * cutoff) / dt);

        static float[] Run(float[] input, float minCutoff, float beta, float dCutoff)
        {
            var s = new OneEuroState();
            var y = new float[input.Length];
            for (int i = 0; i < input.Length; i++) y[i] = OneEuroFilter.Step(ref s, input[i], Dt, minCutoff, beta, dCutoff);
            return y;
        }

        [Test]
        public void AlphaIsTheFirstOrderLowPassFactor()
        {
            foreach (float fc in new[] { 0.1f, 1f, 4.5f, 30f })
                Assert.AreEqual(A(fc, Dt), OneEuroFilter.Alpha(fc, Dt), 1e-6, "fc " + fc);
        }

        [Test]
        public void AConstantStaysConstant()
        {
            foreach (float c in new[] { 0f, 1.25f, -3.7f, 1234.5f })
            {
                float[] y = Run(Filled(200, c), 1f, 2f, 1f);
                for (int i = 0; i < y.Length; i++) Assert.AreEqual(c, y[i], 1e-6 * Math.Max(1.0, Math.Abs(c)), $"c {c} frame {i}");
            }
        }

        [Test]
        public void WithoutBetaAStepFollowsTheFirstOrderLowPassAtTheMinCutoff()
        {
            // From rest at 0, a unit step at frame 1: y_n = 1 - (1 - a)^n.
            var x = new float[120];
            for (int i = 1; i < x.Length; i++) x[i] = 1f;
            double a = A(1.5, Dt);
            float[] y = Run(x, 1.5f, 0f, 1f);
            Assert.AreEqual(0f, y[0]);
            for (int n = 1; n < x.Length; n++) Assert.AreEqual(1.0 - Math.Pow(1.0 - a, n), y[n], 1e-5, "frame " + n);
        }

        [Test]
        public void ASlowStepFollowsTheMinCutoffEvenWithBeta()
        {
            // A 0.1 mm step moves at most 6 mm/s, so beta = 0.5 lifts the cutoff by at most 0.003 Hz: the normalised
            // response stays within 0.5 % of the low-pass at the min cutoff.
            var x = new float[120];
            for (int i = 1; i < x.Length; i++) x[i] = 1e-4f;
            double a = A(1f, Dt);
            float[] y = Run(x, 1f, 0.5f, 1f);
            for (int n = 1; n < x.Length; n++)
            {
                double expected = 1.0 - Math.Pow(1.0 - a, n);
                Assert.AreEqual(expected, y[n] / 1e-4, 5e-3 * expected + 1e-4, "frame " + n);
            }
        }

        [Test]
        public void OnARampTheCutoffRisesWithSpeedAsTheFormulaSays()
        {
            // Steady state on x = v t: the speed estimate settles at D = (x_t - y_{t-1}) / dt = v / a and the lag at
            // L = x - y = v dt (1 - a) / a, where a = alpha(minCutoff + beta D): solved here by fixed-point iteration.
            const float minCutoff = 1f, beta = 0.8f, dCutoff = 1f;
            double previousLagSeconds = double.PositiveInfinity;
            foreach (double v in new[] { 0.05, 0.5, 2.0 })
            {
                double a = A(minCutoff, Dt);
                for (int k = 0; k < 200; k++) a = A(minCutoff + beta * v / a, Dt);
                double lag = v * Dt * (1 - a) / a;
                var x = new float[1200];
                for (int i = 0; i < x.Length; i++) x[i] = (float)(v * i * Dt);
                float[] y = Run(x, minCutoff, beta, dCutoff);
                double got = x[x.Length - 1] - y[y.Length - 1];
                Assert.AreEqual(lag, got, 2e-3 * lag + 1e-6, "speed " + v);
                double cutoff = minCutoff + beta * v / a;
                Assert.Greater(cutoff, minCutoff + beta * v, "the speed estimate D = v / a exceeds v");
                // The faster the motion, the higher the cutoff and the shorter the lag in time.
                Assert.Less(lag / v, previousLagSeconds, "speed " + v);
                previousLagSeconds = lag / v;
            }
        }

        [Test]
        public void TheFilterIsCausal()
        {
            var rng = new Pcg32(5);
            var a = new float[100];
            for (int i = 0; i < a.Length; i++) a[i] = (float)rng.NextGaussian();
            var b = (float[])a.Clone();
            for (int i = 60; i < b.Length; i++) b[i] += 10f;
            float[] ya = Run(a, 1f, 1f, 1f), yb = Run(b, 1f, 1f, 1f);
            for (int i = 0; i < 60; i++) Assert.AreEqual(ya[i], yb[i], "frame " + i + " may not see later inputs");
            Assert.AreNotEqual(ya[60], yb[60]);
        }

        [Test]
        public void AResetStateLetsTheNextSamplePassThrough()
        {
            var s = new OneEuroState();
            for (int i = 0; i < 30; i++) OneEuroFilter.Step(ref s, i * 0.1f, Dt, 1f, 1f, 1f);
            Assert.AreNotEqual(5f, OneEuroFilter.Step(ref s, 5f, Dt, 1f, 1f, 1f));
            Span<OneEuroState> states = stackalloc OneEuroState[] { s, s };
            SampleFilter.Reset(states);
            Assert.AreEqual(5f, OneEuroFilter.Step(ref states[0], 5f, Dt, 1f, 1f, 1f));
        }

        [Test]
        public void ANonFiniteSamplePassesThroughAndRestartsTheChannel()
        {
            var s = new OneEuroState();
            for (int i = 0; i < 10; i++) OneEuroFilter.Step(ref s, 1f, Dt, 1f, 1f, 1f);
            Assert.IsNaN(OneEuroFilter.Step(ref s, float.NaN, Dt, 1f, 1f, 1f));
            Assert.AreEqual(7f, OneEuroFilter.Step(ref s, 7f, Dt, 1f, 1f, 1f), "restarted");
            Assert.AreEqual(3f, OneEuroFilter.Step(ref s, 3f, float.NaN, 1f, 1f, 1f), "a bad dt passes through");
            Assert.AreEqual(1e30f, OneEuroFilter.Step(ref s, 1e30f, Dt, 1f, 1f, 1f));
            float y = OneEuroFilter.Step(ref s, -3e38f, Dt, 1f, 1f, 1f);
            Assert.IsTrue(float.IsFinite(y), "an overflow restarts from the sample");
        }

        [Test]
        public void FilterMatchesTheTrainerOnTheGoldenSignals()
        {
            GoldenFile g = GoldenFile.Load("filter.txt");
            int n = (int)g.Scalar("frames");
            int nanFrame = (int)g.Scalar("nan_frame");
            float dt = (float)g.Scalar("dt");
            Assert.AreEqual(Dt, dt);
            float[] sig = g.GetFloats("signals"), p = g.GetFloats("params");
            Assert.That(p.Length / 3, Is.GreaterThanOrEqualTo(3));
            for (int set = 0; set < p.Length / 3; set++)
            {
                float[] expected = g.GetFloats("filtered_" + set);
                for (int c = 0; c < 4; c++)
                {
                    var s = new OneEuroState();
                    int differs = 0;
                    for (int t = 0; t < n; t++)
                    {
                        float x = c == 3 && t == nanFrame ? float.NaN : sig[4 * t + c];
                        float y = OneEuroFilter.Step(ref s, x, dt, p[3 * set], p[3 * set + 1], p[3 * set + 2]);
                        if (float.IsNaN(x)) { Assert.IsNaN(y); continue; }
                        Assert.AreEqual(expected[4 * t + c], y, 1e-6, $"set {set} channel {c} frame {t}");
                        if (y != x) differs++;
                    }
                    Assert.Greater(differs, c == 0 ? 10 : n / 2, $"set {set} channel {c} must be filtered");
                }
            }
        }

        static float[] Filled(int n, float v)
        {
            var a = new float[n];
            for (int i = 0; i < n; i++) a[i] = v;
            return a;
        }
    }
}
