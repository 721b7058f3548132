using System;
using System.Globalization;
using System.Text;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class ModelManifestTests
    {
        /// <summary>A valid egomdm.json whose fields the test can override (null: leave the key out).</summary>
        static string Json(string format = "\"egomdm-model\"", string version = "\"1.0\"", string mode = "\"diffusion\"",
            string cond = "69", string x = "125", string hidden = "256", string ctx = "128", string fps = "60",
            string diffusion = "{\"schedule\": \"cosine\", \"steps\": 1000}", string k = "5",
            string mean = null, string std = null, string files = null, int values = 125)
        {
            var s = new StringBuilder("{\n");
            void Add(string key, string v) { if (v != null) s.Append($"  \"{key}\": {v},\n"); }
            Add("format", format); Add("version", version); Add("mode", mode);
            Add("cond_dim", cond); Add("x_dim", x); Add("hidden", hidden); Add("ctx_dim", ctx); Add("fps", fps);
            Add("diffusion", diffusion); Add("default_sampling_steps", k);
            Add("x_mean", mean ?? Floats(values, i => 0.01 * i - 0.5));
            Add("x_std", std ?? Floats(values, i => 0.1 + 0.001 * i));
            s.Append("  \"files\": ").Append(files ?? "{\"encoder\": {\"name\": \"enc.onnx\", \"sha256\": \"ABC\"}, \"denoiser\": \"den.onnx\"}");
            s.Append("\n}\n");
            return s.ToString();
        }

        static string Floats(int n, Func<int, double> f)
        {
            var parts = new string[n];
            for (int i = 0; i < n; i++) parts[i] = f(i).ToString("R", CultureInfo.InvariantCulture);
            return "[" + string.Join(", ", parts) + "]";
        }

        static string Refused(string json) =>
            Assert.Throws<ModelManifestException>(() => ModelManifest.Parse(json, "m.json")).Message;

        [Test]
        public void ReadsEveryField()
        {
            ModelManifest m = ModelManifest.Parse(Json(), "m.json");
            Assert.AreEqual("egomdm-model", m.Format);
            Assert.AreEqual("1.0", m.Version);
            Assert.AreEqual(MotionModelMode.Diffusion, m.Mode);
            Assert.AreEqual(69, m.ConditionSize); Assert.AreEqual(125, m.SampleSize);
            Assert.AreEqual(256, m.StateSize); Assert.AreEqual(128, m.ContextSize);
            Assert.AreEqual(60, m.Fps); Assert.AreEqual("cosine", m.Schedule); Assert.AreEqual(1000, m.TrainingSteps);
            Assert.AreEqual(5, m.DefaultSamplingSteps);
            for (int i = 0; i < 125; i++)
            {
                Assert.AreEqual((float)(0.01 * i - 0.5), m.SampleMean[i]);
                Assert.AreEqual((float)(0.1 + 0.001 * i), m.SampleStd[i]);
            }
            Assert.AreEqual("enc.onnx", m.EncoderFile); Assert.AreEqual("abc", m.EncoderSha256);
            Assert.AreEqual("den.onnx", m.DenoiserFile); Assert.IsNull(m.DenoiserSha256);
            MotionModelInfo info = m.ToModelInfo();
            Assert.AreEqual(MotionModelMode.Diffusion, info.Mode);
            Assert.AreSame(m.SampleStd, info.SampleStd);
            Assert.AreEqual(5, info.DefaultSamplingSteps);
        }

        [Test]
        public void AcceptsANumericVersionAndDefaults()
        {
            ModelManifest m = ModelManifest.Parse(Json(version: "1", fps: null, k: null, diffusion: null, mode: "\"regression\""), "m.json");
            Assert.AreEqual("1", m.Version);
            Assert.AreEqual(MotionModelMode.Regression, m.Mode);
            Assert.AreEqual(60, m.Fps); Assert.AreEqual(5, m.DefaultSamplingSteps); Assert.AreEqual(1000, m.TrainingSteps);
        }

        [Test]
        public void FlatFileEntriesOverrideTheFilesObject()
        {
            string json = Json().Replace("\"format\"", "\"encoder_file\": \"e2.onnx\", \"sha256\": {\"den.onnx\": \"FF\"}, \"format\"");
            ModelManifest m = ModelManifest.Parse(json, "m.json");
            Assert.AreEqual("e2.onnx", m.EncoderFile);
            Assert.AreEqual("ff", m.DenoiserSha256);
        }

        // The messages are the CLI's (DotNet~/EgoMDM.Runtime.Tests/OnnxMotionModelTests checks them through a folder).
        [Test]
        public void RefusesAnotherFormatVersionOrMode()
        {
            StringAssert.Contains("m.json: format is 'other', expected 'egomdm-model'", Refused(Json(format: "\"other\"")));
            StringAssert.Contains("version 2.0 is not supported (this runtime reads version 1.x)", Refused(Json(version: "\"2.0\"")));
            StringAssert.Contains("version 'v1' is not a version number", Refused(Json(version: "\"v1\"")));
            StringAssert.Contains("'version' must be a number or a string", Refused(Json(version: "true")));
            StringAssert.Contains("mode is 'gan', expected 'diffusion' or 'regression'", Refused(Json(mode: "\"gan\"")));
            StringAssert.Contains("m.json: missing 'format'", Refused(Json(format: null)));
            StringAssert.Contains("'format' must be a string", Refused(Json(format: "3")));
        }

        [Test]
        public void RefusesAnotherLayout()
        {
            StringAssert.Contains("cond_dim is 70, the runtime builds 69 condition floats", Refused(Json(cond: "70")));
            StringAssert.Contains("x_dim is 124, the runtime decodes 125 sample floats", Refused(Json(x: "124", values: 124)));
            StringAssert.Contains("missing 'cond_dim'", Refused(Json(cond: null)));
            StringAssert.Contains("'hidden' is 0, expected a positive integer", Refused(Json(hidden: "0")));
            StringAssert.Contains("'hidden' must be an integer", Refused(Json(hidden: "2.5")));
            StringAssert.Contains("'ctx_dim' must be an integer", Refused(Json(ctx: "1e12")));
            StringAssert.Contains("hidden is 100000, more than 65536", Refused(Json(hidden: "100000")));
            StringAssert.Contains("fps is 30, the runtime ticks at 60 Hz", Refused(Json(fps: "30")));
            StringAssert.Contains("the runtime samples the cosine schedule with T = 1000",
                Refused(Json(diffusion: "{\"schedule\": \"linear\", \"steps\": 1000}")));
            StringAssert.Contains("default_sampling_steps is 0, expected 1..1000", Refused(Json(k: "0")));
            StringAssert.Contains("expected a JSON object at the top level", Refused("[1]"));
        }

        [Test]
        public void RefusesMalformedJsonWithThePosition()
        {
            string e = Refused("{ \"format\": ");
            StringAssert.StartsWith("m.json is not valid JSON (line 1, column 13: unexpected end of the document", e);
            StringAssert.EndsWith("; re-export the model.", e);
        }

        [Test]
        public void RefusesBadNormalisation()
        {
            StringAssert.Contains("x_std[5] is 0, expected a positive number at most 100",
                Refused(Json(std: Floats(125, i => i == 5 ? 0 : 1))));
            StringAssert.Contains("x_std[7] is -0.5", Refused(Json(std: Floats(125, i => i == 7 ? -0.5 : 1))));
            StringAssert.Contains("'x_std' has 10 values, x_dim says 125", Refused(Json(std: Floats(10, i => 1))));
            StringAssert.Contains("x_mean[3] is not a number", Refused(Json(mean: "[0, 0, 0, \"a\"" + new string(' ', 0) + string.Concat(System.Linq.Enumerable.Repeat(", 0", 121)) + "]")));
            StringAssert.Contains("'x_mean' must be an array of 125 numbers", Refused(Json(mean: "3")));
        }

        [Test]
        public void RefusesPhysicallyImpossibleNormalisation()
        {
            // 1e38 is a finite float, but x_norm * std overflows for |x_norm| > 3.4: refused with the reason.
            string e = Refused(Json(std: Floats(125, i => i == 9 ? 1e38 : 1)));
            StringAssert.Contains("x_std[9] is 1E+38, expected a positive number at most 100", e);
            StringAssert.Contains("position in metres", e);
            StringAssert.Contains("x_std[9] is 100.5", Refused(Json(std: Floats(125, i => i == 9 ? 100.5 : 1))));
            StringAssert.Contains("x_mean[2] is -1000, expected a number between -100 and 100", Refused(Json(mean: Floats(125, i => i == 2 ? -1000 : 0))));
            // Larger than a float, smaller than a double: refused by the same bound, not turned into infinity.
            StringAssert.Contains("x_mean[0] is 1E+300", Refused(Json(mean: Floats(125, i => i == 0 ? 1e300 : 0))));
            // Positive in double but zero in float.
            StringAssert.Contains("x_std[1] is 1E-50", Refused(Json(std: Floats(125, i => i == 1 ? 1e-50 : 1))));
            // NaN (as Python writes it) is not JSON at all.
            StringAssert.Contains("NaN and Infinity are not JSON numbers", Refused(Json(std: "[NaN" + string.Concat(System.Linq.Enumerable.Repeat(", 1", 124)) + "]")));
            // The limit itself is accepted.
            Assert.AreEqual(100f, ModelManifest.Parse(Json(std: Floats(125, i => 100)), "m.json").SampleStd[0]);
        }

        [Test]
        public void RefusesAFileNameThatLeavesTheFolder()
        {
            foreach (string bad in new[] { "../x.onnx", "a/b.onnx", "a\\\\b.onnx", "..", "C:x.onnx", "" })
                StringAssert.Contains("must be a plain file name in the model folder",
                    Refused(Json(files: "{\"encoder\": \"" + bad + "\"}")), bad);
            StringAssert.Contains("files.encoder must be a file name", Refused(Json(files: "{\"encoder\": 3}")));
        }
    }
}
