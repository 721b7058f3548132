using System;
using System.IO;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    public class OnnxMotionModelTests
    {
        static ModelLoadException Refused(TinyModelFolder f) =>
            Assert.Throws<ModelLoadException>(() => OnnxMotionModel.Load(f.Path).Dispose());

        [Test]
        public void EncoderAndDenoiserMatchAnIndependentReference()
        {
            using var f = new TinyModelFolder().Write();
            using var model = OnnxMotionModel.Load(f.Path);
            Assert.AreEqual(69, model.InputSize);
            Assert.AreEqual(f.Hidden, model.StateSize);
            Assert.AreEqual(f.Context, model.ContextSize);
            Assert.AreEqual(125, model.SampleSize);

            var rng = new Pcg32(3);
            var cond = new float[69]; var h = new float[f.Hidden];
            for (int i = 0; i < cond.Length; i++) cond[i] = (float)rng.NextGaussian();
            for (int i = 0; i < h.Length; i++) h[i] = (float)rng.NextGaussian() * 0.5f;
            var hOut = new float[f.Hidden]; var ctx = new float[f.Context];
            var hRef = new float[f.Hidden]; var ctxRef = new float[f.Context];
            model.Step(cond, h, hOut, ctx);
            f.ReferenceStep(cond, h, hRef, ctxRef);
            for (int i = 0; i < hOut.Length; i++) Assert.AreEqual(hRef[i], hOut[i], 1e-5, "h_out " + i);
            for (int i = 0; i < ctx.Length; i++) Assert.AreEqual(ctxRef[i], ctx[i], 1e-5, "ctx " + i);

            var x = new float[125];
            for (int i = 0; i < x.Length; i++) x[i] = (float)rng.NextGaussian();
            var x0 = new float[125]; var x0Ref = new float[125];
            model.Denoise(x, 599, ctx, x0);
            f.ReferenceDenoise(x, 599f, ctx, x0Ref);
            for (int i = 0; i < x0.Length; i++) Assert.AreEqual(x0Ref[i], x0[i], 1e-5, "x0 " + i);
            // The step really reaches the graph (t enters through C).
            var x0Other = new float[125];
            model.Denoise(x, 0, ctx, x0Other);
            Assert.AreNotEqual(x0[0], x0Other[0]);
        }

        [Test]
        public void CallsAllocateNothingInSteadyState()
        {
            using var f = new TinyModelFolder().Write();
            using var model = OnnxMotionModel.Load(f.Path);
            var cond = new float[69]; var h = new float[f.Hidden]; var ctx = new float[f.Context];
            var x = new float[125]; var x0 = new float[125];
            for (int i = 0; i < 10; i++) { model.Step(cond, h, h, ctx); model.Denoise(x, 999, ctx, x0); }
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < 200; i++) { model.Step(cond, h, h, ctx); model.Denoise(x, 999, ctx, x0); }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
            Assert.AreEqual(0, allocated, "bytes allocated by 200 encoder + denoiser calls");
        }

        [Test]
        public void ExposesTheJsonNormalisationAndMode()
        {
            using var f = new TinyModelFolder { Mode = "regression" }.Write();
            using var model = OnnxMotionModel.Load(f.Path);
            Assert.AreEqual(MotionModelMode.Regression, model.Info.Mode);
            Assert.AreEqual(f.Mean[7], model.Info.SampleMean[7]);
            Assert.AreEqual(f.Std[124], model.Info.SampleStd[124]);
        }

        [Test]
        public void RefusesADenoiserWhoseSampleWidthDiffersFromTheJson()
        {
            using var f = new TinyModelFolder { Sample = 120, JsonSample = 125 };
            f.Mean = new float[125]; f.Std = new float[125];
            for (int i = 0; i < 125; i++) f.Std[i] = 1f;
            f.Write();
            var e = Refused(f);
            StringAssert.Contains("denoiser input 'x_t' has width 120, egomdm.json says x_dim 125", e.Message);
        }

        [Test]
        public void RefusesAnEncoderWhoseStateWidthDiffersFromTheJson()
        {
            using var f = new TinyModelFolder { JsonHidden = 16 }.Write();
            var e = Refused(f);
            StringAssert.Contains("encoder input 'h' has width 8, egomdm.json says hidden 16", e.Message);
        }

        [Test]
        public void RefusesAStepInputWiderThanOne()
        {
            using var f = new TinyModelFolder { StepWidth = 2 }.Write();
            StringAssert.Contains("denoiser input 't' has width 2", Refused(f).Message);
        }

        [Test]
        public void RefusesAGraphThatDoesNotMatchItsSha256()
        {
            using var f = new TinyModelFolder().Write();
            File.AppendAllText(f.DenoiserPath, " ");
            var e = Refused(f);
            StringAssert.Contains("egomdm_denoiser.onnx has SHA-256", e.Message);
            StringAssert.Contains("different exports", e.Message);
        }

        [Test]
        public void LoadsWithoutShaButChecksNothingThen()
        {
            using var f = new TinyModelFolder { WriteSha = false }.Write();
            using var model = OnnxMotionModel.Load(f.Path);
            Assert.IsNull(model.Manifest.DenoiserSha256);
        }

        [Test]
        public void RefusesAnotherFormatOrVersion()
        {
            using var f = new TinyModelFolder { Format = "something-else" }.Write();
            StringAssert.Contains("format is 'something-else'", Refused(f).Message);
            f.Format = "egomdm-model"; f.Version = "2.0"; f.WriteJson();
            StringAssert.Contains("version 2.0 is not supported", Refused(f).Message);
            f.Version = "1.3"; f.Mode = "gan"; f.WriteJson();
            StringAssert.Contains("mode is 'gan'", Refused(f).Message);
        }

        [Test]
        public void RefusesBadNormalisation()
        {
            using var f = new TinyModelFolder().Write();
            f.Std[5] = 0f; f.WriteJson();
            StringAssert.Contains("x_std[5] is 0", Refused(f).Message);
            f.Std = new float[10]; f.WriteJson();
            StringAssert.Contains("'x_std' has 10 values, x_dim says 125", Refused(f).Message);
        }

        [Test]
        public void RefusesMissingFilesAndFolders()
        {
            StringAssert.Contains("does not exist", Assert.Throws<ModelLoadException>(() => OnnxMotionModel.Load("/nonexistent/egomdm")).Message);
            using var f = new TinyModelFolder().Write();
            File.Delete(f.EncoderPath);
            StringAssert.Contains("encoder graph", Refused(f).Message);
            File.Delete(f.JsonPath);
            StringAssert.Contains("egomdm.json not found", Refused(f).Message);
        }

        [Test]
        public void RefusesMalformedJson()
        {
            using var f = new TinyModelFolder().Write();
            File.WriteAllText(f.JsonPath, "{ \"format\": ");
            StringAssert.Contains("not valid JSON", Refused(f).Message);
            File.WriteAllText(f.JsonPath, "{ \"format\": \"egomdm-model\", \"version\": 1, \"mode\": \"diffusion\" }");
            StringAssert.Contains("missing 'cond_dim'", Refused(f).Message);
        }

        [Test]
        public void RefusesAFileNameThatLeavesTheFolder()
        {
            using var f = new TinyModelFolder().Write();
            string json = File.ReadAllText(f.JsonPath).Replace("\"name\": \"egomdm_encoder.onnx\"", "\"name\": \"../x.onnx\"");
            File.WriteAllText(f.JsonPath, json);
            StringAssert.Contains("plain file name", Refused(f).Message);
        }
    }
}
