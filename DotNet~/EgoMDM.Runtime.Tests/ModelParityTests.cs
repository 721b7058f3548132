using System;
using EgoMDM.Core;
using EgoMDM.Onnx;
using EgoMDM.Tests;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>The exported graphs on ONNX Runtime, driven by the C# pipeline, against the trainer's torch outputs.</summary>
    public class ModelParityTests
    {
        const double Tolerance = 1e-4;

        static void AssertClose(float[] expected, ReadOnlySpan<float> actual, string what)
        {
            Assert.AreEqual(expected.Length, actual.Length, what + " length");
            double worst = 0; int at = -1;
            for (int i = 0; i < expected.Length; i++)
            {
                double d = Math.Abs(expected[i] - actual[i]);
                if (!(d <= worst)) { worst = d; at = i; }
            }
            TestContext.WriteLine($"{what}: worst |diff| {worst:E2}");
            Assert.That(worst, Is.LessThanOrEqualTo(Tolerance), $"{what}: worst |diff| {worst:E2} at element {at}");
        }

        [Test]
        public void EncoderStepMatchesTheTrainer()
        {
            string folder = BundledModel.ModelFolder();
            GoldenFile g = BundledModel.Golden("model.txt");
            using var model = OnnxMotionModel.Load(folder);
            float[] h = g.GetFloats("h");
            Assert.AreEqual(model.StateSize, h.Length, "model.txt was written for another model than " + folder);
            var ctx = new float[model.ContextSize];
            var hOut = new float[model.StateSize];
            model.Step(g.GetFloats("cond"), h, hOut, ctx);
            AssertClose(g.GetFloats("ctx"), ctx, "ctx");
            AssertClose(g.GetFloats("h_out"), hOut, "h_out");
        }

        [Test]
        public void DenoiserMatchesTheTrainer()
        {
            string folder = BundledModel.ModelFolder();
            GoldenFile g = BundledModel.Golden("model.txt");
            using var model = OnnxMotionModel.Load(folder);
            var x0 = new float[model.SampleSize];
            int t = (int)g.Scalar("t");
            Assert.AreEqual(g.Scalar("t"), t, "integer step");
            model.Denoise(g.GetFloats("x_t"), t, g.GetFloats("ctx"), x0);
            AssertClose(g.GetFloats("x0"), x0, "x0");
        }

        [Test]
        public void TenFrameDdimSequenceMatchesTheTrainer()
        {
            AssertSequenceMatches("seq", 0f);
        }

        [Test]
        public void TenFrameDdimSequenceWithPartlyRefreshedNoiseMatchesTheTrainer()
        {
            GoldenFile g = BundledModel.Golden("model.txt");
            AssertSequenceMatches("seqmix", (float)g.Scalar("seqmix_refresh"));
        }

        static void AssertSequenceMatches(string prefix, float noiseRefresh)
        {
            string folder = BundledModel.ModelFolder();
            GoldenFile g = BundledModel.Golden("model.txt");
            using var model = OnnxMotionModel.Load(folder);
            var sampler = new MotionSampler(model, model, model.Info, 5, 7) { NoiseRefresh = noiseRefresh };
            var x = new float[SampleLayout.Size];
            for (int i = 0; i < 10; i++)
            {
                sampler.Step(g.GetFloats("seq_cond_" + i), x);
                AssertClose(g.GetFloats(prefix + "_x0_" + i), sampler.LastNormalisedSample, prefix + "_x0_" + i);
                AssertClose(g.GetFloats(prefix + "_x_" + i), x, prefix + "_x_" + i);
            }
        }
    }
}
