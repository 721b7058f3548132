using System;
using System.Globalization;

namespace EgoMDM.Core
{
    /// <summary>
    /// egomdm.json (model.md, "ONNX interface"): what the two ONNX graphs are, checked before any graph is opened
    /// so that a wrong or stale model is refused with a message instead of producing garbage poses. Engine-free:
    /// Unity parses the JSON of its model asset with it, the headless tools the file beside the graphs, and both
    /// refuse a mismatched model with the same <see cref="ModelManifestException"/> message. Load time only.
    /// </summary>
    public sealed class ModelManifest
    {
        public const string FileName = "egomdm.json";
        public const string ExpectedFormat = "egomdm-model";
        /// <summary>Major version this reader understands; a newer major means a layout change.</summary>
        public const int SupportedMajorVersion = 1;
        /// <summary>Contract sizes (signals.md, model.md) that the C# signal builder and decoder are written for.</summary>
        public const int ContractConditionSize = 69;
        public const int ContractSampleSize = 125;
        /// <summary>
        /// Largest accepted <c>x_std</c> entry and <c>|x_mean|</c> entry. Every sample entry is a probability, a
        /// rotation-matrix entry, a cosine or sine, or a position in metres within a body's reach of the HMD, so
        /// none is physically beyond a few units; 100 leaves a wide margin and keeps <c>x_norm * std + mean</c>
        /// finite in float32 for any network output the decoder can meet (an <c>x_std</c> of 1e38 overflows to
        /// infinity for |x_norm| above 3.4). Documentation~/model.md.
        /// </summary>
        public const float MaxNormalisation = 100f;
        /// <summary>Largest accepted <c>hidden</c> and <c>ctx_dim</c>: far above any model a headset can run per frame.</summary>
        public const int MaxStateSize = 65536;

        public string Format;
        public string Version;
        public MotionModelMode Mode;
        public int ConditionSize;
        public int SampleSize;
        public int StateSize;
        public int ContextSize;
        public int Fps;
        public string Schedule;
        public int TrainingSteps;
        public int DefaultSamplingSteps;
        public float[] SampleMean;
        public float[] SampleStd;
        public string EncoderFile;
        public string DenoiserFile;
        /// <summary>Lower-case hex, or null when the JSON carries none (then the check is skipped and reported).</summary>
        public string EncoderSha256;
        public string DenoiserSha256;

        public MotionModelInfo ToModelInfo() =>
            new MotionModelInfo(Mode, SampleMean, SampleStd, DefaultSamplingSteps, TrainingSteps);

        /// <summary>
        /// Parses and checks egomdm.json; <paramref name="sourceName"/> prefixes every message (a path or asset
        /// name). Throws <see cref="ModelManifestException"/> for anything this runtime cannot run.
        /// </summary>
        public static ModelManifest Parse(string json, string sourceName = FileName)
        {
            if (json == null) throw new ArgumentNullException(nameof(json));
            JsonValue root;
            try
            {
                root = JsonReader.Parse(json);
            }
            catch (JsonParseException e)
            {
                throw new ModelManifestException($"{sourceName} is not valid JSON ({e.Message}); re-export the model.", e);
            }
            if (root.Kind != JsonKind.Object)
                throw new ModelManifestException($"{sourceName}: expected a JSON object at the top level.");
            var m = new ModelManifest();
            m.Format = RequireString(root, "format", sourceName);
            if (m.Format != ExpectedFormat)
                throw new ModelManifestException($"{sourceName}: format is '{m.Format}', expected '{ExpectedFormat}': this is not an EgoMDM model description.");
            m.Version = RequireVersion(root, sourceName);
            string mode = RequireString(root, "mode", sourceName);
            if (mode == "diffusion") m.Mode = MotionModelMode.Diffusion;
            else if (mode == "regression") m.Mode = MotionModelMode.Regression;
            else throw new ModelManifestException($"{sourceName}: mode is '{mode}', expected 'diffusion' or 'regression'.");

            m.ConditionSize = RequirePositiveInt(root, "cond_dim", sourceName);
            m.SampleSize = RequirePositiveInt(root, "x_dim", sourceName);
            m.StateSize = RequirePositiveInt(root, "hidden", sourceName);
            m.ContextSize = RequirePositiveInt(root, "ctx_dim", sourceName);
            if (m.ConditionSize != ContractConditionSize)
                throw new ModelManifestException($"{sourceName}: cond_dim is {m.ConditionSize}, the runtime builds {ContractConditionSize} condition floats (signals.md); the model was trained for another layout.");
            if (m.SampleSize != ContractSampleSize)
                throw new ModelManifestException($"{sourceName}: x_dim is {m.SampleSize}, the runtime decodes {ContractSampleSize} sample floats (model.md); the model was trained for another layout.");
            if (m.StateSize > MaxStateSize)
                throw new ModelManifestException($"{sourceName}: hidden is {m.StateSize}, more than {MaxStateSize}: not a model a frame can run.");
            if (m.ContextSize > MaxStateSize)
                throw new ModelManifestException($"{sourceName}: ctx_dim is {m.ContextSize}, more than {MaxStateSize}: not a model a frame can run.");
            m.Fps = root.TryGet("fps", out JsonValue fps) ? GetInt(fps, "fps", sourceName) : 60;
            if (m.Fps != 60)
                throw new ModelManifestException($"{sourceName}: fps is {m.Fps}, the runtime ticks at 60 Hz (signals.md).");

            m.Schedule = "cosine";
            m.TrainingSteps = 1000;
            if (root.TryGet("diffusion", out JsonValue diff) && diff.Kind == JsonKind.Object)
            {
                if (diff.TryGet("schedule", out JsonValue s) && s.Kind == JsonKind.String) m.Schedule = s.AsString;
                if (diff.TryGet("steps", out JsonValue st)) m.TrainingSteps = GetInt(st, "diffusion.steps", sourceName);
            }
            if (m.Mode == MotionModelMode.Diffusion && (m.Schedule != "cosine" || m.TrainingSteps != 1000))
                throw new ModelManifestException($"{sourceName}: diffusion is {{schedule '{m.Schedule}', steps {m.TrainingSteps}}}, the runtime samples the cosine schedule with T = 1000 (model.md).");
            m.DefaultSamplingSteps = root.TryGet("default_sampling_steps", out JsonValue k)
                ? GetInt(k, "default_sampling_steps", sourceName) : 5;
            if (m.DefaultSamplingSteps < 1 || m.DefaultSamplingSteps > m.TrainingSteps)
                throw new ModelManifestException($"{sourceName}: default_sampling_steps is {m.DefaultSamplingSteps}, expected 1..{m.TrainingSteps}.");

            m.SampleMean = RequireFloats(root, "x_mean", m.SampleSize, sourceName, false);
            m.SampleStd = RequireFloats(root, "x_std", m.SampleSize, sourceName, true);

            ReadFiles(root, m, sourceName);
            return m;
        }

        // The file entries are read in either of two shapes, {"files": {"encoder": {"name", "sha256"}}} or flat
        // "encoder_file"/"encoder_sha256", so that both the exporter's layout and a hand-written JSON load.
        static void ReadFiles(JsonValue root, ModelManifest m, string src)
        {
            m.EncoderFile = "egomdm_encoder.onnx";
            m.DenoiserFile = "egomdm_denoiser.onnx";
            if (root.TryGet("files", out JsonValue files) && files.Kind == JsonKind.Object)
            {
                ReadFileEntry(files, "encoder", ref m.EncoderFile, ref m.EncoderSha256, src);
                ReadFileEntry(files, "denoiser", ref m.DenoiserFile, ref m.DenoiserSha256, src);
            }
            if (TryString(root, "encoder_file", out string ef)) m.EncoderFile = ef;
            if (TryString(root, "denoiser_file", out string df)) m.DenoiserFile = df;
            if (TryString(root, "encoder_sha256", out string eh)) m.EncoderSha256 = eh;
            if (TryString(root, "denoiser_sha256", out string dh)) m.DenoiserSha256 = dh;
            if (root.TryGet("sha256", out JsonValue sha) && sha.Kind == JsonKind.Object)
            {
                if (TryString(sha, m.EncoderFile, out string a)) m.EncoderSha256 = a;
                if (TryString(sha, m.DenoiserFile, out string b)) m.DenoiserSha256 = b;
            }
            m.EncoderSha256 = m.EncoderSha256?.Trim().ToLowerInvariant();
            m.DenoiserSha256 = m.DenoiserSha256?.Trim().ToLowerInvariant();
            CheckFileName(m.EncoderFile, src);
            CheckFileName(m.DenoiserFile, src);
        }

        static bool TryString(JsonValue obj, string key, out string value)
        {
            value = null;
            if (!obj.TryGet(key, out JsonValue v) || v.Kind != JsonKind.String) return false;
            value = v.AsString;
            return true;
        }

        static void ReadFileEntry(JsonValue files, string key, ref string name, ref string sha, string src)
        {
            if (!files.TryGet(key, out JsonValue e)) return;
            if (e.Kind == JsonKind.String) { name = e.AsString; return; }
            if (e.Kind != JsonKind.Object) throw new ModelManifestException($"{src}: files.{key} must be a file name or {{\"name\", \"sha256\"}}.");
            if (TryString(e, "name", out string n)) name = n;
            else if (TryString(e, "file", out string f)) name = f;
            if (TryString(e, "sha256", out string h)) sha = h;
        }

        static void CheckFileName(string name, string src)
        {
            // A bare file name: the JSON may not point outside its own folder (either separator, any platform).
            if (string.IsNullOrEmpty(name) || name.IndexOf('/') >= 0 || name.IndexOf('\\') >= 0 || name.IndexOf(':') >= 0
                || name == "." || name == ".." || name.IndexOf('\0') >= 0)
                throw new ModelManifestException($"{src}: model file name '{name}' must be a plain file name in the model folder.");
        }

        static string RequireString(JsonValue root, string key, string src)
        {
            if (!root.TryGet(key, out JsonValue e))
                throw new ModelManifestException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            if (e.Kind != JsonKind.String)
                throw new ModelManifestException($"{src}: '{key}' must be a string.");
            return e.AsString;
        }

        static string RequireVersion(JsonValue root, string src)
        {
            if (!root.TryGet("version", out JsonValue e))
                throw new ModelManifestException($"{src}: missing 'version'; re-export the model with Training~ (python -m egomdm_train.export).");
            string text = e.Kind == JsonKind.String ? e.AsString
                : e.Kind == JsonKind.Number ? e.NumberText : null;
            if (text == null) throw new ModelManifestException($"{src}: 'version' must be a number or a string.");
            string majorText = text.Split('.')[0];
            if (!int.TryParse(majorText, NumberStyles.Integer, CultureInfo.InvariantCulture, out int major))
                throw new ModelManifestException($"{src}: version '{text}' is not a version number.");
            if (major != SupportedMajorVersion)
                throw new ModelManifestException($"{src}: version {text} is not supported (this runtime reads version {SupportedMajorVersion}.x); update the package or re-export the model.");
            return text;
        }

        static int RequirePositiveInt(JsonValue root, string key, string src)
        {
            if (!root.TryGet(key, out JsonValue e))
                throw new ModelManifestException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            int v = GetInt(e, key, src);
            if (v <= 0) throw new ModelManifestException($"{src}: '{key}' is {v}, expected a positive integer.");
            return v;
        }

        static int GetInt(JsonValue e, string key, string src)
        {
            if (!e.TryGetInt32(out int v))
                throw new ModelManifestException($"{src}: '{key}' must be an integer.");
            return v;
        }

        static float[] RequireFloats(JsonValue root, string key, int count, string src, bool positive)
        {
            if (!root.TryGet(key, out JsonValue e))
                throw new ModelManifestException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            if (e.Kind != JsonKind.Array)
                throw new ModelManifestException($"{src}: '{key}' must be an array of {count} numbers.");
            int n = e.Count;
            if (n != count)
                throw new ModelManifestException($"{src}: '{key}' has {n} values, x_dim says {count}.");
            var values = new float[n];
            for (int i = 0; i < n; i++)
            {
                JsonValue v = e[i];
                if (v.Kind != JsonKind.Number)
                    throw new ModelManifestException($"{src}: {key}[{i}] is not a number.");
                double d = v.AsNumber;
                float f = (float)d;
                bool ok = positive ? d > 0 && d <= MaxNormalisation && f > 0f : Math.Abs(d) <= MaxNormalisation;
                if (!ok)
                {
                    string what = positive
                        ? $"a positive number at most {Invariant(MaxNormalisation)}"
                        : $"a number between -{Invariant(MaxNormalisation)} and {Invariant(MaxNormalisation)}";
                    throw new ModelManifestException($"{src}: {key}[{i}] is {v.NumberText}, expected {what}: every sample entry is a probability, a rotation entry or a position in metres near the body, so a larger normalisation is a broken export (model.md, \"Normalisation bounds\").");
                }
                values[i] = f;
            }
            return values;
        }

        static string Invariant(float f) => f.ToString(CultureInfo.InvariantCulture);
    }
}
