using System;
using System.Globalization;
using System.IO;
using System.Text;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// A throw-away model folder with a tiny random GRU-less network (tanh of affine maps) whose outputs the tests
    /// recompute in C#; widths and JSON fields can be set wrong on purpose to exercise the load-time refusals.
    /// </summary>
    public sealed class TinyModelFolder : IDisposable
    {
        public int Cond = 69, Hidden = 8, Context = 6, Sample = 125, StepWidth = 1;
        /// <summary>Widths written into the JSON (default: the graph's).</summary>
        public int? JsonSample, JsonHidden;
        public string Format = "egomdm-model", Version = "1", Mode = "diffusion";
        public bool WriteSha = true;
        public float[] Mean, Std;

        public float[] Wc, Wh, Bh, Wx, A, B, C;
        readonly ulong _seed;
        public string Path { get; }

        public TinyModelFolder(int hidden = 8, int context = 6, ulong seed = 1)
        {
            Hidden = hidden; Context = context;
            Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "egomdm-tiny-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(Path);
            _seed = seed;
            Mean = new float[Sample];
            Std = new float[Sample];
            for (int i = 0; i < Sample; i++) { Mean[i] = 0.01f * i; Std[i] = 1f + 0.001f * i; }
        }

        static float[] Random(ref Pcg32 rng, int n, float scale)
        {
            var a = new float[n];
            for (int i = 0; i < n; i++) a[i] = (float)(rng.NextGaussian() * scale);
            return a;
        }

        public string EncoderPath => System.IO.Path.Combine(Path, "egomdm_encoder.onnx");
        public string DenoiserPath => System.IO.Path.Combine(Path, "egomdm_denoiser.onnx");
        public string JsonPath => System.IO.Path.Combine(Path, ModelManifest.FileName);

        public TinyModelFolder Write()
        {
            // Weights are drawn here, after the caller has set the widths.
            var rng = new Pcg32(_seed);
            Wc = Random(ref rng, Cond * Hidden, 0.2f);
            Wh = Random(ref rng, Hidden * Hidden, 0.3f);
            Bh = Random(ref rng, Hidden, 0.1f);
            Wx = Random(ref rng, Hidden * Context, 0.5f);
            A = Random(ref rng, Sample * Sample, 0.1f);
            B = Random(ref rng, Context * Sample, 0.3f);
            C = Random(ref rng, StepWidth * Sample, 0.002f);
            new TinyOnnxWriter()
                .Input("cond", Cond).Input("h", Hidden)
                .Output("ctx", Context).Output("h_out", Hidden)
                .Initializer("Wc", Wc, Cond, Hidden).Initializer("Wh", Wh, Hidden, Hidden)
                .Initializer("Bh", Bh, 1, Hidden).Initializer("Wx", Wx, Hidden, Context)
                .Node("MatMul", new[] { "cond", "Wc" }, "zc").Node("MatMul", new[] { "h", "Wh" }, "zh")
                .Node("Add", new[] { "zc", "zh" }, "z0").Node("Add", new[] { "z0", "Bh" }, "z")
                .Node("Tanh", new[] { "z" }, "h_out").Node("MatMul", new[] { "h_out", "Wx" }, "ctx")
                .Save(EncoderPath);
            new TinyOnnxWriter()
                .Input("x_t", Sample).Input("t", StepWidth).Input("ctx", Context)
                .Output("x0", Sample)
                .Initializer("A", A, Sample, Sample).Initializer("B", B, Context, Sample)
                .Initializer("C", C, StepWidth, Sample)
                .Node("MatMul", new[] { "x_t", "A" }, "ya").Node("MatMul", new[] { "ctx", "B" }, "yb")
                .Node("MatMul", new[] { "t", "C" }, "yc").Node("Add", new[] { "ya", "yb" }, "y0")
                .Node("Add", new[] { "y0", "yc" }, "y").Node("Tanh", new[] { "y" }, "x0")
                .Save(DenoiserPath);
            WriteJson();
            return this;
        }

        public void WriteJson()
        {
            var s = new StringBuilder();
            s.Append("{\n");
            s.Append($"  \"format\": \"{Format}\", \"version\": \"{Version}\", \"mode\": \"{Mode}\",\n");
            s.Append($"  \"cond_dim\": {Cond}, \"x_dim\": {JsonSample ?? Sample}, \"hidden\": {JsonHidden ?? Hidden}, \"ctx_dim\": {Context}, \"fps\": 60,\n");
            s.Append("  \"diffusion\": {\"schedule\": \"cosine\", \"steps\": 1000}, \"default_sampling_steps\": 5,\n");
            s.Append("  \"x_mean\": [").Append(Join(Mean)).Append("],\n");
            s.Append("  \"x_std\": [").Append(Join(Std)).Append("],\n");
            s.Append("  \"files\": {\n");
            s.Append("    \"encoder\": {\"name\": \"egomdm_encoder.onnx\"");
            if (WriteSha) s.Append($", \"sha256\": \"{OnnxMotionModel.Sha256Of(EncoderPath)}\"");
            s.Append("},\n    \"denoiser\": {\"name\": \"egomdm_denoiser.onnx\"");
            if (WriteSha) s.Append($", \"sha256\": \"{OnnxMotionModel.Sha256Of(DenoiserPath)}\"");
            s.Append("}\n  }\n}\n");
            File.WriteAllText(JsonPath, s.ToString());
        }

        static string Join(float[] a)
        {
            var parts = new string[a.Length];
            for (int i = 0; i < a.Length; i++) parts[i] = a[i].ToString("R", CultureInfo.InvariantCulture);
            return string.Join(", ", parts);
        }

        /// <summary>The encoder recomputed in double precision.</summary>
        public void ReferenceStep(float[] cond, float[] h, float[] nextH, float[] ctx)
        {
            for (int j = 0; j < Hidden; j++)
            {
                double z = Bh[j];
                for (int i = 0; i < Cond; i++) z += (double)cond[i] * Wc[i * Hidden + j];
                for (int i = 0; i < Hidden; i++) z += (double)h[i] * Wh[i * Hidden + j];
                nextH[j] = (float)System.Math.Tanh(z);
            }
            for (int k = 0; k < Context; k++)
            {
                double c = 0;
                for (int j = 0; j < Hidden; j++) c += (double)nextH[j] * Wx[j * Context + k];
                ctx[k] = (float)c;
            }
        }

        /// <summary>The denoiser recomputed in double precision.</summary>
        public void ReferenceDenoise(float[] x, float t, float[] ctx, float[] x0)
        {
            for (int j = 0; j < Sample; j++)
            {
                double y = (double)t * C[j];
                for (int i = 0; i < Sample; i++) y += (double)x[i] * A[i * Sample + j];
                for (int i = 0; i < Context; i++) y += (double)ctx[i] * B[i * Sample + j];
                x0[j] = (float)System.Math.Tanh(y);
            }
        }

        public void Dispose()
        {
            try { Directory.Delete(Path, true); } catch (IOException) { } catch (UnauthorizedAccessException) { }
        }
    }
}
