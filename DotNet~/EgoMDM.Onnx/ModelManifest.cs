using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text.Json;
using EgoMDM.Core;

namespace EgoMDM.Onnx
{
    /// <summary>
    /// egomdm.json (model.md, "ONNX interface"): what the two ONNX graphs are, checked before any graph is opened
    /// so that a wrong or stale folder is refused with a message instead of producing garbage poses.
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

        public static ModelManifest Load(string folder)
        {
            string path = Path.Combine(folder, FileName);
            if (!File.Exists(path))
                throw new ModelLoadException($"{path} not found: a model folder holds {FileName}, egomdm_encoder.onnx and egomdm_denoiser.onnx (the bundled one is Runtime/Models).");
            string text = File.ReadAllText(path);
            try
            {
                return Parse(text, path);
            }
            catch (JsonException e)
            {
                throw new ModelLoadException($"{path} is not valid JSON ({e.Message}); re-export the model.", e);
            }
        }

        public static ModelManifest Parse(string json, string sourceName = FileName)
        {
            using JsonDocument doc = JsonDocument.Parse(json);
            JsonElement root = doc.RootElement;
            if (root.ValueKind != JsonValueKind.Object)
                throw new ModelLoadException($"{sourceName}: expected a JSON object at the top level.");
            var m = new ModelManifest();
            m.Format = RequireString(root, "format", sourceName);
            if (m.Format != ExpectedFormat)
                throw new ModelLoadException($"{sourceName}: format is '{m.Format}', expected '{ExpectedFormat}': this is not an EgoMDM model description.");
            m.Version = RequireVersion(root, sourceName);
            string mode = RequireString(root, "mode", sourceName);
            if (mode == "diffusion") m.Mode = MotionModelMode.Diffusion;
            else if (mode == "regression") m.Mode = MotionModelMode.Regression;
            else throw new ModelLoadException($"{sourceName}: mode is '{mode}', expected 'diffusion' or 'regression'.");

            m.ConditionSize = RequirePositiveInt(root, "cond_dim", sourceName);
            m.SampleSize = RequirePositiveInt(root, "x_dim", sourceName);
            m.StateSize = RequirePositiveInt(root, "hidden", sourceName);
            m.ContextSize = RequirePositiveInt(root, "ctx_dim", sourceName);
            if (m.ConditionSize != ContractConditionSize)
                throw new ModelLoadException($"{sourceName}: cond_dim is {m.ConditionSize}, the runtime builds {ContractConditionSize} condition floats (signals.md); the model was trained for another layout.");
            if (m.SampleSize != ContractSampleSize)
                throw new ModelLoadException($"{sourceName}: x_dim is {m.SampleSize}, the runtime decodes {ContractSampleSize} sample floats (model.md); the model was trained for another layout.");
            m.Fps = root.TryGetProperty("fps", out JsonElement fps) ? GetInt(fps, "fps", sourceName) : 60;
            if (m.Fps != 60)
                throw new ModelLoadException($"{sourceName}: fps is {m.Fps}, the runtime ticks at 60 Hz (signals.md).");

            m.Schedule = "cosine";
            m.TrainingSteps = 1000;
            if (root.TryGetProperty("diffusion", out JsonElement diff) && diff.ValueKind == JsonValueKind.Object)
            {
                if (diff.TryGetProperty("schedule", out JsonElement s) && s.ValueKind == JsonValueKind.String) m.Schedule = s.GetString();
                if (diff.TryGetProperty("steps", out JsonElement st)) m.TrainingSteps = GetInt(st, "diffusion.steps", sourceName);
            }
            if (m.Mode == MotionModelMode.Diffusion && (m.Schedule != "cosine" || m.TrainingSteps != 1000))
                throw new ModelLoadException($"{sourceName}: diffusion is {{schedule '{m.Schedule}', steps {m.TrainingSteps}}}, the runtime samples the cosine schedule with T = 1000 (model.md).");
            m.DefaultSamplingSteps = root.TryGetProperty("default_sampling_steps", out JsonElement k)
                ? GetInt(k, "default_sampling_steps", sourceName) : 5;
            if (m.DefaultSamplingSteps < 1 || m.DefaultSamplingSteps > m.TrainingSteps)
                throw new ModelLoadException($"{sourceName}: default_sampling_steps is {m.DefaultSamplingSteps}, expected 1..{m.TrainingSteps}.");

            m.SampleMean = RequireFloats(root, "x_mean", m.SampleSize, sourceName, false);
            m.SampleStd = RequireFloats(root, "x_std", m.SampleSize, sourceName, true);

            ReadFiles(root, m, sourceName);
            return m;
        }

        // The file entries are read in either of two shapes, {"files": {"encoder": {"name", "sha256"}}} or flat
        // "encoder_file"/"encoder_sha256", so that both the exporter's layout and a hand-written JSON load.
        static void ReadFiles(JsonElement root, ModelManifest m, string src)
        {
            m.EncoderFile = "egomdm_encoder.onnx";
            m.DenoiserFile = "egomdm_denoiser.onnx";
            if (root.TryGetProperty("files", out JsonElement files) && files.ValueKind == JsonValueKind.Object)
            {
                ReadFileEntry(files, "encoder", ref m.EncoderFile, ref m.EncoderSha256, src);
                ReadFileEntry(files, "denoiser", ref m.DenoiserFile, ref m.DenoiserSha256, src);
            }
            if (root.TryGetProperty("encoder_file", out JsonElement ef) && ef.ValueKind == JsonValueKind.String) m.EncoderFile = ef.GetString();
            if (root.TryGetProperty("denoiser_file", out JsonElement df) && df.ValueKind == JsonValueKind.String) m.DenoiserFile = df.GetString();
            if (root.TryGetProperty("encoder_sha256", out JsonElement eh) && eh.ValueKind == JsonValueKind.String) m.EncoderSha256 = eh.GetString();
            if (root.TryGetProperty("denoiser_sha256", out JsonElement dh) && dh.ValueKind == JsonValueKind.String) m.DenoiserSha256 = dh.GetString();
            if (root.TryGetProperty("sha256", out JsonElement sha) && sha.ValueKind == JsonValueKind.Object)
            {
                if (sha.TryGetProperty(m.EncoderFile, out JsonElement a) && a.ValueKind == JsonValueKind.String) m.EncoderSha256 = a.GetString();
                if (sha.TryGetProperty(m.DenoiserFile, out JsonElement b) && b.ValueKind == JsonValueKind.String) m.DenoiserSha256 = b.GetString();
            }
            m.EncoderSha256 = m.EncoderSha256?.Trim().ToLowerInvariant();
            m.DenoiserSha256 = m.DenoiserSha256?.Trim().ToLowerInvariant();
            CheckFileName(m.EncoderFile, src);
            CheckFileName(m.DenoiserFile, src);
        }

        static void ReadFileEntry(JsonElement files, string key, ref string name, ref string sha, string src)
        {
            if (!files.TryGetProperty(key, out JsonElement e)) return;
            if (e.ValueKind == JsonValueKind.String) { name = e.GetString(); return; }
            if (e.ValueKind != JsonValueKind.Object) throw new ModelLoadException($"{src}: files.{key} must be a file name or {{\"name\", \"sha256\"}}.");
            if (e.TryGetProperty("name", out JsonElement n) && n.ValueKind == JsonValueKind.String) name = n.GetString();
            else if (e.TryGetProperty("file", out JsonElement f) && f.ValueKind == JsonValueKind.String) name = f.GetString();
            if (e.TryGetProperty("sha256", out JsonElement h) && h.ValueKind == JsonValueKind.String) sha = h.GetString();
        }

        static void CheckFileName(string name, string src)
        {
            // A bare file name: the JSON may not point outside its own folder.
            if (string.IsNullOrEmpty(name) || name != Path.GetFileName(name) || name == "." || name == "..")
                throw new ModelLoadException($"{src}: model file name '{name}' must be a plain file name in the model folder.");
        }

        static string RequireString(JsonElement root, string key, string src)
        {
            if (!root.TryGetProperty(key, out JsonElement e))
                throw new ModelLoadException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            if (e.ValueKind != JsonValueKind.String)
                throw new ModelLoadException($"{src}: '{key}' must be a string.");
            return e.GetString();
        }

        static string RequireVersion(JsonElement root, string src)
        {
            if (!root.TryGetProperty("version", out JsonElement e))
                throw new ModelLoadException($"{src}: missing 'version'; re-export the model with Training~ (python -m egomdm_train.export).");
            string text = e.ValueKind == JsonValueKind.String ? e.GetString()
                : e.ValueKind == JsonValueKind.Number ? e.GetRawText() : null;
            if (text == null) throw new ModelLoadException($"{src}: 'version' must be a number or a string.");
            string majorText = text.Split('.')[0];
            if (!int.TryParse(majorText, NumberStyles.Integer, CultureInfo.InvariantCulture, out int major))
                throw new ModelLoadException($"{src}: version '{text}' is not a version number.");
            if (major != SupportedMajorVersion)
                throw new ModelLoadException($"{src}: version {text} is not supported (this runtime reads version {SupportedMajorVersion}.x); update the package or re-export the model.");
            return text;
        }

        static int RequirePositiveInt(JsonElement root, string key, string src)
        {
            if (!root.TryGetProperty(key, out JsonElement e))
                throw new ModelLoadException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            int v = GetInt(e, key, src);
            if (v <= 0) throw new ModelLoadException($"{src}: '{key}' is {v}, expected a positive integer.");
            return v;
        }

        static int GetInt(JsonElement e, string key, string src)
        {
            if (e.ValueKind != JsonValueKind.Number || !e.TryGetInt32(out int v))
                throw new ModelLoadException($"{src}: '{key}' must be an integer.");
            return v;
        }

        static float[] RequireFloats(JsonElement root, string key, int count, string src, bool positive)
        {
            if (!root.TryGetProperty(key, out JsonElement e))
                throw new ModelLoadException($"{src}: missing '{key}'; re-export the model with Training~ (python -m egomdm_train.export).");
            if (e.ValueKind != JsonValueKind.Array)
                throw new ModelLoadException($"{src}: '{key}' must be an array of {count} numbers.");
            int n = e.GetArrayLength();
            if (n != count)
                throw new ModelLoadException($"{src}: '{key}' has {n} values, x_dim says {count}.");
            var values = new float[n];
            int i = 0;
            foreach (JsonElement v in e.EnumerateArray())
            {
                if (v.ValueKind != JsonValueKind.Number)
                    throw new ModelLoadException($"{src}: {key}[{i}] is not a number.");
                float f = (float)v.GetDouble();
                if (!float.IsFinite(f) || (positive && !(f > 0f)))
                    throw new ModelLoadException($"{src}: {key}[{i}] is {f.ToString(CultureInfo.InvariantCulture)}, expected a finite{(positive ? " positive" : "")} number.");
                values[i++] = f;
            }
            return values;
        }
    }
}
