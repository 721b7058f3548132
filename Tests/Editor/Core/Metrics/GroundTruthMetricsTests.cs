using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The ground truth's own metrics (<see cref="MetricAccumulator.GroundTruthResult"/>): closed forms, the
    /// same frames as the prediction's, and the trainer's figures on Tests/Golden/metrics.txt.</summary>
    public class GroundTruthMetricsTests
    {
        const int J = 22;
        const double Dt = 1.0 / 60.0;

        [Test]
        public void TheGroundTruthsJitterOfACubicIsSixTimesItsCoefficient()
        {
            // g(t) = c t^3 along a unit direction: the third difference is exactly 6 c dt^3, so Jitter = 6 c / 100
            // (10^2 m/s^3) on every term, whatever the prediction does.
            const double c = 50.0;
            var dir = new Vec3(1f / 3f, 2f / 3f, 2f / 3f);
            var acc = new MetricAccumulator();
            var rng = new Pcg32(2);
            for (int f = 0; f < 12; f++)
            {
                double t = f * Dt;
                var gt = new Vec3[J];
                var pred = new Vec3[J];
                for (int j = 0; j < J; j++)
                {
                    gt[j] = new Vec3(0.01f * j, 1f, 0f) + dir * (float)(c * t * t * t);
                    pred[j] = gt[j] + new Vec3(0.01f * (float)rng.NextGaussian(), 0f, 0f);
                }
                acc.Add(pred, gt);
            }
            MetricResults g = acc.GroundTruthResult();
            Assert.AreEqual(6.0 * c / 100.0, g.jitter, 2e-3);
            Assert.AreEqual(9 * J, g.jitterTerms);
            Assert.AreEqual(0.0, g.mpjpe);
            Assert.AreEqual(0.0, g.mpjve);
            Assert.Greater(acc.Result().jitter, 10 * g.jitter, "the noisy prediction's own Jitter is reported apart");
        }

        [Test]
        public void TheGroundTruthsSkateAndGroundHaveTheirClosedForms()
        {
            // Every joint 2 cm above the floor, sliding 0.5 cm per frame along x: all four foot joints count as in
            // contact (under 1 cm a frame), so Skate = 0.5 cm; Ground = floating / 2 = 1 cm.
            var acc = new MetricAccumulator();
            for (int f = 0; f < 8; f++)
            {
                var gt = new Vec3[J];
                for (int j = 0; j < J; j++) gt[j] = new Vec3(0.005f * f, 0.02f + 0.05f * j, 0f);
                acc.Add(gt, gt);
            }
            MetricResults g = acc.GroundTruthResult();
            Assert.AreEqual(0.5, g.skate, 1e-4);
            Assert.AreEqual(7 * 4, g.skateTerms);
            Assert.AreEqual(2.0, g.floating, 1e-4);
            Assert.AreEqual(1.0, g.ground, 1e-4);
        }

        [Test]
        public void TheGroundTruthSkipsTheFramesThePredictionSkips()
        {
            var acc = new MetricAccumulator();
            var gt = new Vec3[J];
            for (int f = 0; f < 10; f++)
            {
                for (int j = 0; j < J; j++) gt[j] = new Vec3(0.001f * f * f * f, 1f, 0f);
                var pred = (Vec3[])gt.Clone();
                if (f == 5) pred[3] = new Vec3(float.NaN, 0f, 0f);
                acc.Add(pred, gt);
            }
            MetricResults g = acc.GroundTruthResult();
            Assert.AreEqual(9, g.frames);
            // Chains 0..4 and 6..9: third differences at frames 3, 4 and 9.
            Assert.AreEqual(3 * J, g.jitterTerms);
            acc.Clear();
            Assert.AreEqual(0, acc.GroundTruthResult().frames);
        }

        [Test]
        public void MetricsMatchTheTrainerOnTheGoldenSequences()
        {
            GoldenFile g = GoldenFile.Load("metrics.txt");
            double[] seqs = g.Get("sequences");
            int nanFrame = (int)g.Scalar("nan_frame");
            float[] pred = g.GetFloats("pred"), gt = g.GetFloats("gt"), masks = g.GetFloats("masks");
            var acc = new MetricAccumulator();
            int frame = 0;
            foreach (double len in seqs)
            {
                acc.BeginSequence();
                for (int i = 0; i < (int)len; i++, frame++)
                {
                    var p = new Vec3[J];
                    var q = new Vec3[J];
                    for (int j = 0; j < J; j++)
                    {
                        int o = (frame * J + j) * 3;
                        p[j] = new Vec3(pred[o], pred[o + 1], pred[o + 2]);
                        q[j] = new Vec3(gt[o], gt[o + 1], gt[o + 2]);
                    }
                    if (frame == nanFrame) p[0] = new Vec3(float.NaN, 0f, 0f);
                    acc.Add(p, q, masks[2 * frame] > 0.5f, masks[2 * frame + 1] > 0.5f);
                }
            }
            MetricResults r = acc.Result(), t = acc.GroundTruthResult();
            Assert.AreEqual(1, r.skippedFrames);
            Check(g, "pred_", r);
            Check(g, "gt_", t);
            Assert.Greater(t.jitter, 0.0);
            Assert.Greater(t.skate, 0.0);
            Assert.Greater(t.ground, 0.0);
        }

        static void Check(GoldenFile g, string prefix, MetricResults m)
        {
            void Is(string key, double v)
            {
                double e = g.Scalar(prefix + key);
                Assert.AreEqual(e, v, 1e-6 * Math.Max(1.0, Math.Abs(e)), prefix + key);
            }
            Is("MPJPE", m.mpjpe); Is("UPE", m.upe); Is("LPE", m.lpe); Is("HPE", m.hpe); Is("RPE", m.rpe);
            Is("MPJVE", m.mpjve); Is("Jitter", m.jitter); Is("Skate", m.skate); Is("Ground", m.ground);
            Is("Penetration", m.penetration); Is("Floating", m.floating); Is("HPE_masked", m.hpeMasked);
        }
    }
}
