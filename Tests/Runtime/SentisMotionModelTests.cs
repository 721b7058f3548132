using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// The Sentis backend on the golden vectors of Tests/Golden/model.txt, which the trainer wrote with torch and
    /// which ONNX Runtime reproduces within 1e-4 (DotNet~/EgoMDM.Runtime.Tests/ModelParityTests): the same
    /// graphs on Sentis' CPU backend must give the same outputs within <see cref="Tolerance"/> (its Burst kernels
    /// may sum in another order than ONNX Runtime's).
    /// </summary>
    public class SentisMotionModelTests
    {
        const double Tolerance = 2e-4;

        static ModelDescription Description() =>
            ModelDescription.Parse(TestModels.Manifest.text, "egomdm.json");

        static SentisMotionModel Create(ModelDescription d)
        {
            bool ok = SentisMotionModel.TryCreate(TestModels.Encoder, TestModels.Denoiser, d.layout, InferenceDevice.Cpu,
                out SentisMotionModel model, out string error);
            Assert.IsTrue(ok, error);
            return model;
        }

        static void AssertClose(float[] expected, ReadOnlySpan<float> actual, string what)
        {
            Assert.AreEqual(expected.Length, actual.Length, what + " length");
            double worst = 0;
            int at = -1;
            for (int i = 0; i < expected.Length; i++)
            {
                double d = Math.Abs(expected[i] - actual[i]);
                if (!(d <= worst)) { worst = d; at = i; }
            }
            TestContext.WriteLine(what + ": worst |diff| " + worst.ToString("E2"));
            Assert.That(worst, Is.LessThanOrEqualTo(Tolerance), what + ": worst |diff| " + worst.ToString("E2") + " at " + at);
        }

        [Test]
        public void EncoderStepGivesTheGoldenContextAndState()
        {
            Dictionary<string, float[]> g = TestModels.Golden("model.txt");
            using (SentisMotionModel model = Create(Description()))
            {
                var ctx = new float[model.ContextSize];
                var hOut = new float[model.StateSize];
                model.Step(g["cond"], g["h"], hOut, ctx);
                AssertClose(g["ctx"], ctx, "ctx");
                AssertClose(g["h_out"], hOut, "h_out");
                // Twice in a row: pooled outputs and staging buffers give the same answer again.
                model.Step(g["cond"], g["h"], hOut, ctx);
                AssertClose(g["ctx"], ctx, "ctx, second call");
            }
        }

        [Test]
        public void DenoiserGivesTheGoldenCleanSample()
        {
            Dictionary<string, float[]> g = TestModels.Golden("model.txt");
            using (SentisMotionModel model = Create(Description()))
            {
                var x0 = new float[model.SampleSize];
                model.Denoise(g["x_t"], (int)g["t"][0], g["ctx"], x0);
                AssertClose(g["x0"], x0, "x0");
            }
        }

        [Test]
        public void TenFrameDdimSequenceGivesTheGoldenSamples()
        {
            Dictionary<string, float[]> g = TestModels.Golden("model.txt");
            ModelDescription d = Description();
            using (SentisMotionModel model = Create(d))
            {
                var sampler = new MotionSampler(model, model, d.info, 5, 7);
                var sample = new float[SampleLayout.Size];
                int frames = 0;
                for (int f = 0; g.ContainsKey("seq_cond_" + f); f++, frames++)
                {
                    sampler.Step(g["seq_cond_" + f], sample);
                    AssertClose(g["seq_x0_" + f], sampler.LastNormalisedSample, "seq_x0_" + f);
                }
                Assert.Greater(frames, 5);
            }
        }

        [Test]
        public void AManifestThatDoesNotFitTheGraphsIsRefusedWithTheReason()
        {
            var wrong = new MotionTensorLayout(ConditionLayout.Size, 128, 256, SampleLayout.Size);
            bool ok = SentisMotionModel.TryCreate(TestModels.Encoder, TestModels.Denoiser, wrong, InferenceDevice.Cpu,
                out SentisMotionModel model, out string error);
            Assert.IsFalse(ok);
            Assert.IsNull(model);
            StringAssert.Contains("'h' has width 256, expected 128", error);
        }

        [Test]
        public void AMissingAssetIsRefusedWithTheReason()
        {
            bool ok = SentisMotionModel.TryCreate(null, TestModels.Denoiser, Description().layout, InferenceDevice.Cpu,
                out SentisMotionModel model, out string error);
            Assert.IsFalse(ok);
            StringAssert.Contains("no encoder model", error);
        }
    }
}
