using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class MetricAccumulatorTests
    {
        const int J = 22;
        static readonly int[] Lower = { 1, 2, 4, 5, 7, 8, 10, 11 };

        static Vec3[] Filled(Vec3 v)
        {
            var a = new Vec3[J];
            for (int j = 0; j < J; j++) a[j] = v;
            return a;
        }

        [Test]
        public void PositionErrorsOfAHandMadeFrame()
        {
            // GT: every joint at (0, 0.5, 0). Prediction offsets: pelvis 2 cm, wrists 3 cm, the other 11 upper
            // joints 1 cm, the 8 lower joints 5 cm (a 3-4-5 triangle).
            // RPE 2, HPE 3, LPE 5, UPE (2 + 3 + 3 + 11) / 14 = 19/14, MPJPE (19 + 8*5) / 22 = 59/22.
            Vec3[] gt = Filled(new Vec3(0, 0.5f, 0));
            Vec3[] pred = Filled(new Vec3(0, 0.51f, 0));
            pred[0] = new Vec3(0.02f, 0.5f, 0);
            pred[20] = new Vec3(0, 0.5f, 0.03f);
            pred[21] = new Vec3(-0.03f, 0.5f, 0);
            foreach (int j in Lower) pred[j] = new Vec3(0.03f, 0.5f, 0.04f);
            var acc = new MetricAccumulator();
            acc.Add(pred, gt);
            acc.Add(pred, gt); // a second identical frame changes no mean
            MetricResults r = acc.Result();
            Assert.That(r.rpe, Is.EqualTo(2.0).Within(1e-4));
            Assert.That(r.hpe, Is.EqualTo(3.0).Within(1e-4));
            Assert.That(r.lpe, Is.EqualTo(5.0).Within(1e-4));
            Assert.That(r.upe, Is.EqualTo(19.0 / 14.0).Within(1e-4));
            Assert.That(r.mpjpe, Is.EqualTo(59.0 / 22.0).Within(1e-4));
            Assert.That(r.frames, Is.EqualTo(2));
            Assert.That(r.mpjve, Is.EqualTo(0.0).Within(1e-9));
            Assert.That(r.maskedHandTerms, Is.EqualTo(0));
            Assert.That(r.hpeMasked, Is.EqualTo(0.0));
        }

        [Test]
        public void VelocityErrorOfAConstantDrift()
        {
            // GT still; prediction drifts 1 cm per frame along x: 0.01 m * 60 /s = 60 cm/s on every term, and a
            // constant velocity has zero third derivative.
            var acc = new MetricAccumulator();
            Vec3[] gt = Filled(new Vec3(0, 1, 0));
            for (int t = 0; t < 6; t++) acc.Add(Filled(new Vec3(0.01f * t, 1, 0)), gt);
            MetricResults r = acc.Result();
            Assert.That(r.mpjve, Is.EqualTo(60.0).Within(1e-3));
            Assert.That(r.velocityTerms, Is.EqualTo(5 * 22));
            Assert.That(r.jitter, Is.EqualTo(0.0).Within(1e-3));
            Assert.That(r.jitterTerms, Is.EqualTo(3 * 22));
        }

        [Test]
        public void JitterOfACubicAndOfAnImpulse()
        {
            // x = 0.001 t^3 m: third difference 0.006 m, times 60^3 = 1296 m/s^3 = 12.96 (10^2 m/s^3).
            var acc = new MetricAccumulator();
            Vec3[] gt = Filled(Vec3.Zero);
            for (int t = 0; t < 5; t++) acc.Add(Filled(new Vec3(0.001f * t * t * t, 0, 0)), gt);
            Assert.That(acc.Result().jitter, Is.EqualTo(12.96).Within(1e-3));

            // One joint jumps 1 mm up at frame 3 only: third differences 0.001 (t=3) and -0.003 (t=4) for it,
            // 0 for the 21 others: (0.004 * 2160) / 44 terms = 0.196363...
            acc = new MetricAccumulator();
            for (int t = 0; t < 5; t++)
            {
                Vec3[] p = Filled(Vec3.Zero);
                if (t == 3) p[9] = new Vec3(0, 0.001f, 0);
                acc.Add(p, gt);
            }
            Assert.That(acc.Result().jitter, Is.EqualTo(0.004 * 2160 / 44).Within(1e-5));
        }

        [Test]
        public void SkateCountsOnlyGroundTruthContactFrames()
        {
            // Feet GT still on frames 0-2 (contact at t = 1, 2), moving 2 cm at t = 3 (no contact).
            // Predicted left ankle slides 5 cm horizontally (3, 4) plus 1 cm vertically every frame: terms
            // 5 + 5 for joint 7, 0 for joints 8, 10, 11 -> 10 / 8 = 1.25 cm.
            var acc = new MetricAccumulator();
            for (int t = 0; t < 4; t++)
            {
                Vec3[] gt = Filled(new Vec3(0, t == 3 ? 0.02f : 0f, 0));
                Vec3[] p = Filled(Vec3.Zero);
                p[7] = new Vec3(0.03f * t, 0.01f * t, 0.04f * t);
                acc.Add(p, gt);
            }
            MetricResults r = acc.Result();
            Assert.That(r.skateTerms, Is.EqualTo(8));
            Assert.That(r.skate, Is.EqualTo(1.25).Within(1e-4));
        }

        [Test]
        public void GroundSplitsPenetrationAndFloating()
        {
            // Frame 0 lowest joint at -2 cm, frame 1 lowest at +6 cm: penetration 2/2 = 1, floating 6/2 = 3, Ground 2.
            var acc = new MetricAccumulator();
            Vec3[] a = Filled(new Vec3(0, 1, 0)); a[10] = new Vec3(0, -0.02f, 0);
            Vec3[] b = Filled(new Vec3(0, 1, 0)); b[3] = new Vec3(0, 0.06f, 0);
            acc.Add(a, a);
            acc.Add(b, b);
            MetricResults r = acc.Result();
            Assert.That(r.penetration, Is.EqualTo(1.0).Within(1e-4));
            Assert.That(r.floating, Is.EqualTo(3.0).Within(1e-4));
            Assert.That(r.ground, Is.EqualTo(2.0).Within(1e-4));
            Assert.That(r.mpjpe, Is.EqualTo(0.0));
        }

        [Test]
        public void MaskedHandErrorUsesOnlyMaskedFrames()
        {
            // Wrist errors 3 cm (left) and 4 cm (right) on both frames; left masked on frame 0, right on frame 1
            // and frame 0 too: (3 + 4 + 4) / 3.
            Vec3[] gt = Filled(Vec3.Zero);
            Vec3[] p = Filled(Vec3.Zero);
            p[20] = new Vec3(0.03f, 0, 0);
            p[21] = new Vec3(0, 0.04f, 0);
            var acc = new MetricAccumulator();
            acc.Add(p, gt, leftTracked: false, rightTracked: false);
            acc.Add(p, gt, leftTracked: true, rightTracked: false);
            MetricResults r = acc.Result();
            Assert.That(r.maskedHandTerms, Is.EqualTo(3));
            Assert.That(r.hpeMasked, Is.EqualTo(11.0 / 3.0).Within(1e-4));
        }

        [Test]
        public void DerivativesNeverCrossASequenceBoundary()
        {
            // Two still sequences 1 m apart: without the reset, one frame would show a 6000 cm/s velocity error.
            var acc = new MetricAccumulator();
            Vec3[] gt = Filled(Vec3.Zero);
            for (int t = 0; t < 3; t++) acc.Add(Filled(Vec3.Zero), gt);
            acc.BeginSequence();
            for (int t = 0; t < 3; t++) acc.Add(Filled(new Vec3(1, 0, 0)), gt);
            MetricResults r = acc.Result();
            Assert.That(r.mpjve, Is.EqualTo(0.0));
            Assert.That(r.velocityTerms, Is.EqualTo(4 * 22));
            Assert.That(r.jitterTerms, Is.EqualTo(0));
            Assert.That(r.mpjpe, Is.EqualTo(50.0).Within(1e-4));
        }

        [Test]
        public void NonFiniteFramesAreSkippedAndBreakTheChain()
        {
            var acc = new MetricAccumulator();
            Vec3[] gt = Filled(Vec3.Zero);
            acc.Add(Filled(Vec3.Zero), gt);
            Vec3[] bad = Filled(Vec3.Zero); bad[5] = new Vec3(float.NaN, 0, 0);
            acc.Add(bad, gt);
            acc.Add(Filled(new Vec3(1, 0, 0)), gt);
            acc.Add(new Vec3[3], gt);
            MetricResults r = acc.Result();
            Assert.That(r.skippedFrames, Is.EqualTo(2));
            Assert.That(r.frames, Is.EqualTo(2));
            Assert.That(r.velocityTerms, Is.EqualTo(0));
            Assert.That(double.IsNaN(r.mpjpe), Is.False);
            Assert.That(new MetricAccumulator().Result().mpjpe, Is.EqualTo(0.0), "empty accumulator reports 0, not NaN");
        }

        [Test]
        public void StreamingMatchesBruteForceOverWholeArrays()
        {
            // Independent reference: the formulas evaluated on whole sequences with explicit indexing.
            var rng = new Pcg32(17);
            int[] lengths = { 7, 1, 12 };
            var acc = new MetricAccumulator();
            double sumVel = 0, sumJit = 0, sumSkate = 0, sumPe = 0; long nVel = 0, nJit = 0, nSkate = 0, nPe = 0;
            foreach (int n in lengths)
            {
                var p = new Vec3[n][];
                var g = new Vec3[n][];
                for (int t = 0; t < n; t++)
                {
                    p[t] = new Vec3[J]; g[t] = new Vec3[J];
                    for (int j = 0; j < J; j++)
                    {
                        g[t][j] = new Vec3(0.1f * j, 0.05f * j + (float)rng.NextDouble() * 0.012f, 0.002f * t);
                        p[t][j] = g[t][j] + new Vec3((float)rng.NextGaussian() * 0.02f, (float)rng.NextGaussian() * 0.02f, (float)rng.NextGaussian() * 0.02f);
                    }
                }
                acc.BeginSequence();
                for (int t = 0; t < n; t++) acc.Add(p[t], g[t]);
                for (int t = 0; t < n; t++)
                    for (int j = 0; j < J; j++)
                    {
                        sumPe += 100 * Vec3.Distance(p[t][j], g[t][j]); nPe++;
                        if (t >= 1) { sumVel += 100 * 60 * ((p[t][j] - p[t - 1][j]) - (g[t][j] - g[t - 1][j])).Length; nVel++; }
                        if (t >= 3) { sumJit += 2160 * (p[t][j] - 3 * p[t - 1][j] + 3 * p[t - 2][j] - p[t - 3][j]).Length; nJit++; }
                        if (t >= 1 && (j == 7 || j == 8 || j == 10 || j == 11) && (g[t][j] - g[t - 1][j]).Length < 0.01f)
                        {
                            Vec3 d = p[t][j] - p[t - 1][j];
                            sumSkate += 100 * Math.Sqrt(d.x * d.x + d.z * d.z); nSkate++;
                        }
                    }
            }
            MetricResults r = acc.Result();
            Assert.That(nSkate, Is.GreaterThan(0));
            Assert.That(r.mpjpe, Is.EqualTo(sumPe / nPe).Within(1e-3));
            Assert.That(r.mpjve, Is.EqualTo(sumVel / nVel).Within(1e-2));
            Assert.That(r.jitter, Is.EqualTo(sumJit / nJit).Within(1e-2));
            Assert.That(r.skate, Is.EqualTo(sumSkate / nSkate).Within(1e-3));
            Assert.That(r.skateTerms, Is.EqualTo(nSkate));
        }

        [Test]
        public void AddingFramesAllocatesNothing()
        {
            var acc = new MetricAccumulator();
            Vec3[] gt = Filled(Vec3.Zero), p = Filled(new Vec3(0, 1, 0));
            for (int i = 0; i < 10; i++) acc.Add(p, gt, i % 2 == 0, true);
            acc.Result(); // warm up JIT
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                acc.Add(p, gt, i % 2 == 0, true);
                if (i % 100 == 0) acc.Result();
            }, "MetricAccumulator.Add + Result");
        }
    }
}
