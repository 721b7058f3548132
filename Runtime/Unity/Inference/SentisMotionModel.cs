using System;
using EgoMDM.Core;
using Unity.Collections;
#if EGOMDM_INFERENCE_ENGINE
using Unity.InferenceEngine;
#else
using Unity.Sentis;
#endif

namespace EgoMDM
{
    /// <summary>
    /// The two EgoMDM graphs on a Sentis (or Inference Engine, with <c>EGOMDM_INFERENCE_ENGINE</c>) worker each,
    /// bound by the core's <see cref="MotionTensorLayout"/>: the Unity counterpart of the .NET tools'
    /// OnnxMotionModel. Input tensors and their staging NativeArrays are made once at <see cref="TryCreate(ModelAsset, ModelAsset, MotionTensorLayout, InferenceDevice, int, out SentisMotionModel, out string)"/>; a
    /// call copies the inputs in, uploads, schedules, completes the output and copies it out, so it allocates
    /// nothing on the CPU backend. Outputs are copied before the next schedule (they go back to the worker's
    /// pool then), which is also what makes <c>h_out</c> safe to feed back as <c>h</c>.
    /// <para>As <see cref="IBatchedMotionModel"/> one call runs up to <see cref="BatchCapacity"/> avatars' rows. The
    /// importer keeps the graphs' symbolic batch dimension (a named dim becomes a dynamic param), so any batch runs,
    /// but a worker re-plans its tensors whenever an input shape changes. So the rows are padded up to the next
    /// power of two with input tensors made for each of those sizes at creation: the worker sees a handful of
    /// shapes, avatars joining and leaving change the shape only when the count crosses a power of two, and the
    /// padding costs at most as many rows again. As <see cref="IRecurrentEncoder"/> / <see cref="IDenoiser"/> it is a
    /// batch of one.</para>
    /// Not thread-safe; dispose it.
    /// </summary>
    public sealed class SentisMotionModel : IRecurrentEncoder, IDenoiser, IBatchedMotionModel, IDisposable
    {
        readonly MotionTensorLayout _layout;
        readonly bool _gpu;
        readonly int _capacity;
        Worker _encoder, _denoiser;
        // Input tensors per padded size (index i holds 2^i rows).
        Tensor<float>[] _cond, _state, _noisy, _step, _context;
        NativeArray<float> _condIn, _stateIn, _noisyIn, _stepIn, _contextIn;
        bool _disposed;

        public MotionTensorLayout Layout => _layout;
        /// <summary>Most rows one call runs (a power of two); a larger batch is split by the caller.</summary>
        public int BatchCapacity => _capacity;
        public int MaxBatch => _capacity;
        public InferenceDevice Device => _gpu ? InferenceDevice.Gpu : InferenceDevice.Cpu;

        public int InputSize => _layout.ConditionSize;
        public int StateSize => _layout.StateSize;
        public int ContextSize => _layout.ContextSize;
        public int SampleSize => _layout.SampleSize;
        int IDenoiser.ConditionSize => _layout.ContextSize;

        /// <summary>Largest batch capacity accepted (rows of one call).</summary>
        public const int MaxBatchCapacity = 1024;

        SentisMotionModel(MotionTensorLayout layout, InferenceDevice device, int capacity)
        {
            _layout = layout;
            _gpu = device == InferenceDevice.Gpu;
            _capacity = PaddedRows(Math.Max(1, Math.Min(capacity, MaxBatchCapacity)));
        }

        /// <summary>The power of two at or above <paramref name="rows"/>.</summary>
        static int PaddedRows(int rows)
        {
            int p = 1;
            while (p < rows) p <<= 1;
            return p;
        }

        static int SizeIndex(int paddedRows)
        {
            int i = 0;
            while ((1 << i) < paddedRows) i++;
            return i;
        }

        /// <summary>Makes the workers, tensors and staging arrays; what was made before a failure is released by
        /// <see cref="Dispose"/>.</summary>
        void Open(MotionTensorLayout layout, Model encoder, Model denoiser)
        {
            BackendType backend = _gpu ? BackendType.GPUCompute : BackendType.CPU;
            _encoder = new Worker(encoder, backend);
            _denoiser = new Worker(denoiser, backend);
            int sizes = SizeIndex(_capacity) + 1;
            _cond = NewInputs(layout.condition, sizes, ref _condIn);
            _state = NewInputs(layout.state, sizes, ref _stateIn);
            _noisy = NewInputs(layout.noisy, sizes, ref _noisyIn);
            _step = NewInputs(layout.step, sizes, ref _stepIn);
            _context = NewInputs(layout.denoiserContext, sizes, ref _contextIn);
        }

        Tensor<float>[] NewInputs(TensorSpec spec, int sizes, ref NativeArray<float> staging)
        {
            staging = new NativeArray<float>(spec.Length(_capacity), Allocator.Persistent, NativeArrayOptions.ClearMemory);
            var tensors = new Tensor<float>[sizes];
            for (int i = 0; i < sizes; i++) tensors[i] = new Tensor<float>(new TensorShape(1 << i, spec.width), true);
            return tensors;
        }

        /// <summary>A model for one avatar at a time (batch capacity 1).</summary>
        public static bool TryCreate(ModelAsset encoder, ModelAsset denoiser, MotionTensorLayout layout, InferenceDevice device,
            out SentisMotionModel model, out string error) =>
            TryCreate(encoder, denoiser, layout, device, 1, out model, out error);

        /// <summary>
        /// Loads both graphs and checks them against the manifest's layout: every input by name, float32,
        /// [batch, width] with a dynamic batch or 1, every output by name, nothing extra. False with one sentence
        /// in <paramref name="error"/> (a missing asset, a wrong name or size) and nothing left allocated.
        /// Runs one warm-up call of each graph, so the first frame does not pay for it.
        /// </summary>
        /// <param name="batchCapacity">rows one call runs, rounded up to a power of two (1..<see cref="MaxBatchCapacity"/>)</param>
        public static bool TryCreate(ModelAsset encoder, ModelAsset denoiser, MotionTensorLayout layout, InferenceDevice device,
            int batchCapacity, out SentisMotionModel model, out string error)
        {
            model = null;
            if (layout == null) { error = "no model layout (read egomdm.json first)."; return false; }
            if (encoder == null) { error = "no encoder model is assigned (Runtime/Models/egomdm_encoder.onnx)."; return false; }
            if (denoiser == null) { error = "no denoiser model is assigned (Runtime/Models/egomdm_denoiser.onnx)."; return false; }
            Model e, d;
            try
            {
                e = ModelLoader.Load(encoder);
                d = ModelLoader.Load(denoiser);
            }
            catch (Exception x)
            {
                error = $"the model assets could not be loaded ({x.Message}); re-import Runtime/Models.";
                return false;
            }
            error = Check(e, layout.EncoderInputs(), layout.EncoderOutputs(), "encoder " + encoder.name)
                ?? Check(d, layout.DenoiserInputs(), layout.DenoiserOutputs(), "denoiser " + denoiser.name);
            if (error != null) return false;
            try
            {
                model = new SentisMotionModel(layout, device, batchCapacity);
                model.Open(layout, e, d);
                model.WarmUp();
                return true;
            }
            catch (Exception x)
            {
                model?.Dispose();
                model = null;
                error = $"the {device} backend could not run the model ({x.Message}).";
                return false;
            }
        }

        /// <summary>Null when the graph declares exactly these inputs and outputs, else what differs.</summary>
        public static string Check(Model model, TensorSpec[] inputs, TensorSpec[] outputs, string role)
        {
            if (model == null) return role + " did not load.";
            if (model.inputs.Count != inputs.Length)
                return $"{role} has {model.inputs.Count} inputs, the layout expects {inputs.Length} ({Names(inputs)}).";
            foreach (TensorSpec spec in inputs)
            {
                int at = model.inputs.FindIndex(i => i.name == spec.name);
                if (at < 0) return $"{role} has no input '{spec.name}' (expected {Names(inputs)}); the graph is not an EgoMDM export.";
                Model.Input input = model.inputs[at];
                int[] dims;
                if (input.shape.isRankDynamic) dims = Array.Empty<int>();
                else
                {
                    dims = new int[input.shape.rank];
                    for (int i = 0; i < dims.Length; i++) dims[i] = input.shape.Get(i);
                }
                string problem = spec.Check(role + " input", input.dataType == DataType.Float, dims);
                if (problem != null) return problem + " The manifest and the graph come from different exports.";
            }
            foreach (TensorSpec spec in outputs)
                if (model.outputs.FindIndex(o => o.name == spec.name) < 0)
                    return $"{role} has no output '{spec.name}' (expected {Names(outputs)}).";
            return null;
        }

        static string Names(TensorSpec[] specs)
        {
            var names = new string[specs.Length];
            for (int i = 0; i < specs.Length; i++) names[i] = specs[i].name;
            return string.Join(", ", names);
        }

        void WarmUp()
        {
            var cond = new float[InputSize];
            var state = new float[StateSize];
            var ctx = new float[ContextSize];
            var next = new float[StateSize];
            var x = new float[SampleSize];
            var clean = new float[SampleSize];
            Step(cond, state, next, ctx);
            Denoise(x, 0, ctx, clean);
        }

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context) =>
            StepBatch(1, input, state, nextState, context);

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean) =>
            DenoiseBatch(1, noisy, step, condition, clean);

        /// <summary>One recurrent step of <paramref name="batch"/> packed rows (1..<see cref="BatchCapacity"/>; more are
        /// refused with ArgumentOutOfRangeException: <see cref="BodyTrackerBatch"/> splits at <see cref="MaxBatch"/>).</summary>
        public void StepBatch(int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            int padded = Padded(batch), at = SizeIndex(padded);
            Stage(input, batch, padded, _layout.condition, _condIn, _cond[at]);
            Stage(state, batch, padded, _layout.state, _stateIn, _state[at]);
            _encoder.SetInput(_layout.condition.name, _cond[at]);
            _encoder.SetInput(_layout.state.name, _state[at]);
            _encoder.Schedule();
            Read(_encoder, _layout.context.name, context.Slice(0, batch * ContextSize));
            Read(_encoder, _layout.stateOut.name, nextState.Slice(0, batch * StateSize));
        }

        /// <summary>One denoiser call of <paramref name="batch"/> packed rows, all at <paramref name="step"/>.</summary>
        public void DenoiseBatch(int batch, ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            int padded = Padded(batch), at = SizeIndex(padded);
            Stage(noisy, batch, padded, _layout.noisy, _noisyIn, _noisy[at]);
            Stage(condition, batch, padded, _layout.denoiserContext, _contextIn, _context[at]);
            _stepIn.AsSpan().Slice(0, padded).Fill(step);
            _step[at].Upload(_stepIn.GetSubArray(0, padded));
            _denoiser.SetInput(_layout.noisy.name, _noisy[at]);
            _denoiser.SetInput(_layout.step.name, _step[at]);
            _denoiser.SetInput(_layout.denoiserContext.name, _context[at]);
            _denoiser.Schedule();
            Read(_denoiser, _layout.clean.name, clean.Slice(0, batch * SampleSize));
        }

        int Padded(int batch)
        {
            if (batch < 1 || batch > _capacity)
                throw new ArgumentOutOfRangeException(nameof(batch), batch, $"this model runs 1 to {_capacity} rows a call");
            return PaddedRows(batch);
        }

        /// <summary>Copies <paramref name="rows"/> rows into the staging array, zeros the padding rows (each row is
        /// computed on its own, so they change nothing but stay finite) and uploads the padded size.</summary>
        static void Stage(ReadOnlySpan<float> source, int rows, int padded, TensorSpec spec, NativeArray<float> staging, Tensor<float> tensor)
        {
            Span<float> dst = staging.AsSpan();
            int n = spec.Length(rows), total = spec.Length(padded);
            source.Slice(0, n).CopyTo(dst);
            dst.Slice(n, total - n).Clear();
            tensor.Upload(staging.GetSubArray(0, total));
        }

        /// <summary>Completes an output and copies it into <paramref name="destination"/> before the worker reuses it.</summary>
        void Read(Worker worker, string name, Span<float> destination)
        {
            var output = (Tensor<float>)worker.PeekOutput(name);
            output.CompleteAllPendingOperations();
            if (!_gpu)
            {
                output.AsReadOnlySpan().Slice(0, destination.Length).CopyTo(destination);
                return;
            }
            // GPU data cannot be viewed from the CPU: a blocking copy into a temporary native array.
            NativeArray<float> copy = output.DownloadToNativeArray();
            try { copy.AsReadOnlySpan().Slice(0, destination.Length).CopyTo(destination); }
            finally { copy.Dispose(); }
        }

        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            _encoder?.Dispose();
            _denoiser?.Dispose();
            DisposeAll(_cond);
            DisposeAll(_state);
            DisposeAll(_noisy);
            DisposeAll(_step);
            DisposeAll(_context);
            if (_condIn.IsCreated) _condIn.Dispose();
            if (_stateIn.IsCreated) _stateIn.Dispose();
            if (_noisyIn.IsCreated) _noisyIn.Dispose();
            if (_stepIn.IsCreated) _stepIn.Dispose();
            if (_contextIn.IsCreated) _contextIn.Dispose();
        }

        static void DisposeAll(Tensor<float>[] tensors)
        {
            if (tensors == null) return;
            foreach (Tensor<float> t in tensors) t?.Dispose();
        }
    }
}
