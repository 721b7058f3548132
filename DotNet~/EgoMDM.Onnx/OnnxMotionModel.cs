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
    /// Both graphs are bound to pinned arrays (IOBinding), so a call copies its rows in and out and allocates
    /// nothing. As <see cref="IBatchedMotionModel"/> one call runs many avatars' rows (the graphs' batch dimension
    /// is symbolic): the arrays grow to the largest batch seen and each batch size gets its own bindings the first
    /// time it runs (tensors of exactly that many rows over the same arrays, so no padded rows are computed). As
    /// <see cref="IRecurrentEncoder"/> / <see cref="IDenoiser"/> it is a batch of one. Not thread-safe.
    /// </summary>
    public sealed class OnnxMotionModel : IRecurrentEncoder, IDenoiser, IBatchedMotionModel, IDisposable
    {
        // The names are the core's MotionTensorLayout, which the Sentis backend binds too.
        public const string EncoderCondInput = MotionTensorLayout.EncoderConditionName, EncoderStateInput = MotionTensorLayout.EncoderStateName;
        public const string EncoderContextOutput = MotionTensorLayout.EncoderContextName, EncoderStateOutput = MotionTensorLayout.EncoderStateOutName;
        public const string DenoiserSampleInput = MotionTensorLayout.DenoiserSampleName, DenoiserStepInput = MotionTensorLayout.DenoiserStepName;
        public const string DenoiserContextInput = MotionTensorLayout.DenoiserContextName;
        public const string DenoiserOutput = MotionTensorLayout.DenoiserCleanName;

        /// <summary>Most rows one call takes (a bound, not an allocation: arrays grow as batches need).</summary>
        public const int MaxBatchRows = 4096;

        readonly InferenceSession _encoder, _denoiser;
        readonly RunOptions _runOptions;
        // Pinned by the OrtValues created over them until the next growth.
        float[] _cond, _state, _context, _nextState;
        float[] _noisy, _step, _denoiserContext, _clean;
        int _capacity;
        // Bindings (and the OrtValues they hold) per batch size, made at the first call of that size.
        OrtIoBinding[] _encoderBindings, _denoiserBindings;
        readonly List<IDisposable> _bound = new List<IDisposable>();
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
            Allocate(1);
        }

        public int MaxBatch => MaxBatchRows;

        /// <summary>Rows the arrays hold now.</summary>
        public int BatchCapacity => _capacity;

        /// <summary>Arrays for <paramref name="rows"/> rows; earlier bindings (over the old arrays) are released.</summary>
        void Allocate(int rows)
        {
            ReleaseBindings();
            _capacity = rows;
            _cond = new float[rows * Manifest.ConditionSize];
            _state = new float[rows * Manifest.StateSize];
            _context = new float[rows * Manifest.ContextSize];
            _nextState = new float[rows * Manifest.StateSize];
            _noisy = new float[rows * Manifest.SampleSize];
            _step = new float[rows];
            _denoiserContext = new float[rows * Manifest.ContextSize];
            _clean = new float[rows * Manifest.SampleSize];
            _encoderBindings = new OrtIoBinding[rows + 1];
            _denoiserBindings = new OrtIoBinding[rows + 1];
        }

        void ReleaseBindings()
        {
            for (int i = _bound.Count - 1; i >= 0; i--) _bound[i].Dispose();
            _bound.Clear();
        }

        /// <summary>Makes sure the arrays hold <paramref name="rows"/> rows (growing to at least double, so that a
        /// rising avatar count reallocates a few times only).</summary>
        void Reserve(int rows)
        {
            if (rows <= _capacity) return;
            Allocate(Math.Min(MaxBatchRows, Math.Max(rows, 2 * _capacity)));
        }

        OrtIoBinding EncoderBinding(int rows)
        {
            OrtIoBinding b = _encoderBindings[rows];
            if (b != null) return b;
            b = _encoder.CreateIoBinding();
            _bound.Add(b);
            b.BindInput(EncoderCondInput, Pinned(_cond, rows, Manifest.ConditionSize));
            b.BindInput(EncoderStateInput, Pinned(_state, rows, Manifest.StateSize));
            b.BindOutput(EncoderContextOutput, Pinned(_context, rows, Manifest.ContextSize));
            b.BindOutput(EncoderStateOutput, Pinned(_nextState, rows, Manifest.StateSize));
            return _encoderBindings[rows] = b;
        }

        OrtIoBinding DenoiserBinding(int rows)
        {
            OrtIoBinding b = _denoiserBindings[rows];
            if (b != null) return b;
            b = _denoiser.CreateIoBinding();
            _bound.Add(b);
            b.BindInput(DenoiserSampleInput, Pinned(_noisy, rows, Manifest.SampleSize));
            b.BindInput(DenoiserStepInput, Pinned(_step, rows, 1));
            b.BindInput(DenoiserContextInput, Pinned(_denoiserContext, rows, Manifest.ContextSize));
            b.BindOutput(DenoiserOutput, Pinned(_clean, rows, Manifest.SampleSize));
            return _denoiserBindings[rows] = b;
        }

        /// <summary>A [rows, width] tensor over the first rows of <paramref name="buffer"/>.</summary>
        OrtValue Pinned(float[] buffer, int rows, int width)
        {
            OrtValue v = OrtValue.CreateTensorValueFromMemory(OrtMemoryInfo.DefaultInstance, new Memory<float>(buffer, 0, rows * width),
                new long[] { rows, width });
            _bound.Add(v);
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

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context) =>
            StepBatch(1, input, state, nextState, context);

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean) =>
            DenoiseBatch(1, noisy, step, condition, clean);

        /// <summary>One recurrent step of <paramref name="batch"/> packed rows (1..<see cref="MaxBatchRows"/>).</summary>
        public void StepBatch(int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            CheckBatch(batch);
            Reserve(batch);
            int inW = Manifest.ConditionSize, stW = Manifest.StateSize, ctxW = Manifest.ContextSize;
            input.Slice(0, batch * inW).CopyTo(_cond);
            state.Slice(0, batch * stW).CopyTo(_state);
            _encoder.RunWithBinding(_runOptions, EncoderBinding(batch));
            _nextState.AsSpan(0, batch * stW).CopyTo(nextState);
            _context.AsSpan(0, batch * ctxW).CopyTo(context);
        }

        /// <summary>One denoiser call of <paramref name="batch"/> packed rows, all at <paramref name="step"/>.</summary>
        public void DenoiseBatch(int batch, ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            CheckBatch(batch);
            Reserve(batch);
            int xW = Manifest.SampleSize, ctxW = Manifest.ContextSize;
            noisy.Slice(0, batch * xW).CopyTo(_noisy);
            condition.Slice(0, batch * ctxW).CopyTo(_denoiserContext);
            _step.AsSpan(0, batch).Fill(step);
            _denoiser.RunWithBinding(_runOptions, DenoiserBinding(batch));
            _clean.AsSpan(0, batch * xW).CopyTo(clean);
        }

        static void CheckBatch(int batch)
        {
            if (batch < 1 || batch > MaxBatchRows)
                throw new ArgumentOutOfRangeException(nameof(batch), batch, $"a batch has 1 to {MaxBatchRows} rows");
        }

        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            ReleaseBindings();
            _runOptions.Dispose();
            _encoder.Dispose();
            _denoiser.Dispose();
        }
    }
}
