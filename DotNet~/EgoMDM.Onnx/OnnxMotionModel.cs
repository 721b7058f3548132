using System;
using System.Collections.Generic;
using System.IO;
using System.Security.Cryptography;
using EgoMDM.Core;
using Microsoft.ML.OnnxRuntime;

namespace EgoMDM.Onnx
{
    /// <summary>
    /// The EgoMDM model folder (egomdm.json + egomdm_encoder.onnx + egomdm_denoiser.onnx) on ONNX Runtime, single
    /// threaded and sequential so that a frame's cost is predictable and does not fight the game for cores.
    /// Both graphs are bound once to pinned arrays (IOBinding), so a call copies a few hundred floats and
    /// allocates nothing. One instance serves one avatar (batch 1); it is not thread-safe.
    /// </summary>
    public sealed class OnnxMotionModel : IRecurrentEncoder, IDenoiser, IDisposable
    {
        // The names are the core's MotionTensorLayout, which the Sentis backend binds too.
        public const string EncoderCondInput = MotionTensorLayout.EncoderConditionName, EncoderStateInput = MotionTensorLayout.EncoderStateName;
        public const string EncoderContextOutput = MotionTensorLayout.EncoderContextName, EncoderStateOutput = MotionTensorLayout.EncoderStateOutName;
        public const string DenoiserSampleInput = MotionTensorLayout.DenoiserSampleName, DenoiserStepInput = MotionTensorLayout.DenoiserStepName;
        public const string DenoiserContextInput = MotionTensorLayout.DenoiserContextName;
        public const string DenoiserOutput = MotionTensorLayout.DenoiserCleanName;

        readonly InferenceSession _encoder, _denoiser;
        readonly RunOptions _runOptions;
        readonly OrtIoBinding _encoderBinding, _denoiserBinding;
        readonly List<IDisposable> _owned = new List<IDisposable>();
        // Pinned by the OrtValues created over them for the model's lifetime.
        readonly float[] _cond, _state, _context, _nextState;
        readonly float[] _noisy, _step, _denoiserContext, _clean;
        bool _disposed;

        public ModelManifest Manifest { get; }
        public MotionModelInfo Info { get; }
        public MotionTensorLayout Layout { get; }
        public string Folder { get; }

        public int InputSize => Manifest.ConditionSize;
        public int StateSize => Manifest.StateSize;
        public int ContextSize => Manifest.ContextSize;
        public int SampleSize => Manifest.SampleSize;
        int IDenoiser.ConditionSize => Manifest.ContextSize;

        OnnxMotionModel(string folder, ModelManifest manifest, InferenceSession encoder, InferenceSession denoiser)
        {
            Folder = folder;
            Manifest = manifest;
            Info = manifest.ToModelInfo();
            Layout = new MotionTensorLayout(manifest.ConditionSize, manifest.StateSize, manifest.ContextSize, manifest.SampleSize);
            _encoder = encoder;
            _denoiser = denoiser;
            _runOptions = new RunOptions();
            _owned.Add(_runOptions);

            _cond = new float[manifest.ConditionSize];
            _state = new float[manifest.StateSize];
            _context = new float[manifest.ContextSize];
            _nextState = new float[manifest.StateSize];
            _noisy = new float[manifest.SampleSize];
            _step = new float[1];
            _denoiserContext = new float[manifest.ContextSize];
            _clean = new float[manifest.SampleSize];

            _encoderBinding = _encoder.CreateIoBinding();
            _owned.Add(_encoderBinding);
            _encoderBinding.BindInput(EncoderCondInput, Pinned(_cond));
            _encoderBinding.BindInput(EncoderStateInput, Pinned(_state));
            _encoderBinding.BindOutput(EncoderContextOutput, Pinned(_context));
            _encoderBinding.BindOutput(EncoderStateOutput, Pinned(_nextState));

            _denoiserBinding = _denoiser.CreateIoBinding();
            _owned.Add(_denoiserBinding);
            _denoiserBinding.BindInput(DenoiserSampleInput, Pinned(_noisy));
            _denoiserBinding.BindInput(DenoiserStepInput, Pinned(_step));
            _denoiserBinding.BindInput(DenoiserContextInput, Pinned(_denoiserContext));
            _denoiserBinding.BindOutput(DenoiserOutput, Pinned(_clean));
        }

        OrtValue Pinned(float[] buffer)
        {
            OrtValue v = OrtValue.CreateTensorValueFromMemory(buffer, new long[] { 1, buffer.Length });
            _owned.Add(v);
            return v;
        }

        /// <summary>
        /// Opens a model folder, refusing (with <see cref="ModelLoadException"/>) a malformed JSON, a missing file, a
        /// SHA-256 mismatch, or graphs whose input/output names or widths differ from the JSON.
        /// </summary>
        public static OnnxMotionModel Load(string folder)
        {
            if (!Directory.Exists(folder))
                throw new ModelLoadException($"model folder '{folder}' does not exist; pass the folder that holds {ModelManifest.FileName} (the bundled model is Runtime/Models).");
            ModelManifest m = ModelFolder.ReadManifest(folder);
            string encoderPath = Path.Combine(folder, m.EncoderFile);
            string denoiserPath = Path.Combine(folder, m.DenoiserFile);
            CheckFile(encoderPath, m.EncoderSha256, "encoder");
            CheckFile(denoiserPath, m.DenoiserSha256, "denoiser");

            InferenceSession encoder = null, denoiser = null;
            try
            {
                encoder = OpenSession(encoderPath, "encoder");
                denoiser = OpenSession(denoiserPath, "denoiser");
                CheckTensor(encoder.InputMetadata, EncoderCondInput, m.ConditionSize, "cond_dim", "encoder input");
                CheckTensor(encoder.InputMetadata, EncoderStateInput, m.StateSize, "hidden", "encoder input");
                CheckTensor(encoder.OutputMetadata, EncoderContextOutput, m.ContextSize, "ctx_dim", "encoder output");
                CheckTensor(encoder.OutputMetadata, EncoderStateOutput, m.StateSize, "hidden", "encoder output");
                CheckTensor(denoiser.InputMetadata, DenoiserSampleInput, m.SampleSize, "x_dim", "denoiser input");
                CheckTensor(denoiser.InputMetadata, DenoiserStepInput, 1, null, "denoiser input");
                CheckTensor(denoiser.InputMetadata, DenoiserContextInput, m.ContextSize, "ctx_dim", "denoiser input");
                CheckTensor(denoiser.OutputMetadata, DenoiserOutput, m.SampleSize, "x_dim", "denoiser output");
                CheckNoExtraInputs(encoder, 2, "encoder");
                CheckNoExtraInputs(denoiser, 3, "denoiser");
                return new OnnxMotionModel(folder, m, encoder, denoiser);
            }
            catch
            {
                encoder?.Dispose();
                denoiser?.Dispose();
                throw;
            }
        }

        /// <summary>Lower-case hex SHA-256 of a file.</summary>
        public static string Sha256Of(string path)
        {
            using var stream = File.OpenRead(path);
            using var sha = SHA256.Create();
            return Convert.ToHexString(sha.ComputeHash(stream)).ToLowerInvariant();
        }

        static void CheckFile(string path, string expectedSha, string role)
        {
            if (!File.Exists(path))
                throw new ModelLoadException($"{role} graph {path} not found; {ModelManifest.FileName} names it, so copy the whole exported folder.");
            if (expectedSha == null) return;
            string actual = Sha256Of(path);
            if (actual != expectedSha)
                throw new ModelLoadException($"{Path.GetFileName(path)} has SHA-256 {actual}, {ModelManifest.FileName} says {expectedSha}: the graph and its JSON come from different exports; copy them together.");
        }

        static InferenceSession OpenSession(string path, string role)
        {
            var options = new SessionOptions
            {
                IntraOpNumThreads = 1,
                InterOpNumThreads = 1,
                ExecutionMode = ExecutionMode.ORT_SEQUENTIAL,
                GraphOptimizationLevel = GraphOptimizationLevel.ORT_ENABLE_ALL,
            };
            try
            {
                return new InferenceSession(path, options);
            }
            catch (OnnxRuntimeException e)
            {
                throw new ModelLoadException($"{role} graph {path} could not be opened by ONNX Runtime ({e.Message}); re-export it (opset 15).", e);
            }
            finally
            {
                options.Dispose();
            }
        }

        static void CheckTensor(IReadOnlyDictionary<string, NodeMetadata> meta, string name, int width, string jsonKey, string role)
        {
            if (!meta.TryGetValue(name, out NodeMetadata node))
                throw new ModelLoadException($"{role} '{name}' is missing (the graph has {string.Join(", ", meta.Keys)}); model.md names the interface.");
            if (!node.IsTensor || node.ElementType != typeof(float))
                throw new ModelLoadException($"{role} '{name}' is not a float tensor; model.md expects float32.");
            int[] dims = node.Dimensions;
            if (dims.Length != 2)
                throw new ModelLoadException($"{role} '{name}' has rank {dims.Length}, expected [batch, {width}].");
            if (dims[1] != width)
            {
                string json = jsonKey != null ? $"{ModelManifest.FileName} says {jsonKey} {width}" : $"model.md says {width}";
                throw new ModelLoadException($"{role} '{name}' has width {dims[1]}, {json}.");
            }
            if (dims[0] > 1)
                throw new ModelLoadException($"{role} '{name}' has a fixed batch of {dims[0]}; the batch dimension must be dynamic (or 1).");
        }

        static void CheckNoExtraInputs(InferenceSession s, int expected, string role)
        {
            if (s.InputMetadata.Count != expected)
                throw new ModelLoadException($"{role} graph has {s.InputMetadata.Count} inputs ({string.Join(", ", s.InputMetadata.Keys)}), model.md expects {expected}.");
        }

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            input.Slice(0, _cond.Length).CopyTo(_cond);
            state.Slice(0, _state.Length).CopyTo(_state);
            _encoder.RunWithBinding(_runOptions, _encoderBinding);
            _nextState.AsSpan().CopyTo(nextState);
            _context.AsSpan().CopyTo(context);
        }

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            noisy.Slice(0, _noisy.Length).CopyTo(_noisy);
            condition.Slice(0, _denoiserContext.Length).CopyTo(_denoiserContext);
            _step[0] = step;
            _denoiser.RunWithBinding(_runOptions, _denoiserBinding);
            _clean.AsSpan().CopyTo(clean);
        }

        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            for (int i = _owned.Count - 1; i >= 0; i--) _owned[i].Dispose();
            _encoder.Dispose();
            _denoiser.Dispose();
        }
    }
}
