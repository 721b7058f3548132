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
    /// OnnxMotionModel. Input tensors and their staging NativeArrays are made once at <see cref="TryCreate"/>; a
    /// call copies the inputs in, uploads, schedules, completes the output and copies it out, so it allocates
    /// nothing on the CPU backend. Outputs are copied before the next schedule (they go back to the worker's
    /// pool then), which is also what makes <c>h_out</c> safe to feed back as <c>h</c>.
    /// <para>Tensors are shaped [batch, width] with a batch of <see cref="BatchCapacity"/> rows (one avatar today):
    /// a batched call over many avatars fills more rows of the same buffers without changing the component.</para>
    /// Not thread-safe; dispose it (the component does at disable).
    /// </summary>
    public sealed class SentisMotionModel : IRecurrentEncoder, IDenoiser, IDisposable
    {
        readonly MotionTensorLayout _layout;
        readonly bool _gpu;
        Worker _encoder, _denoiser;
        Tensor<float> _cond, _state, _noisy, _step, _context;
        NativeArray<float> _condIn, _stateIn, _noisyIn, _stepIn, _contextIn;
        bool _disposed;

        public MotionTensorLayout Layout => _layout;
        public int BatchCapacity => 1;
        public InferenceDevice Device => _gpu ? InferenceDevice.Gpu : InferenceDevice.Cpu;

        public int InputSize => _layout.ConditionSize;
        public int StateSize => _layout.StateSize;
        public int ContextSize => _layout.ContextSize;
        public int SampleSize => _layout.SampleSize;
        int IDenoiser.ConditionSize => _layout.ContextSize;

        SentisMotionModel(MotionTensorLayout layout, InferenceDevice device)
        {
            _layout = layout;
            _gpu = device == InferenceDevice.Gpu;
        }

        /// <summary>Makes the workers, tensors and staging arrays; what was made before a failure is released by
        /// <see cref="Dispose"/>.</summary>
        void Open(MotionTensorLayout layout, Model encoder, Model denoiser)
        {
            BackendType backend = _gpu ? BackendType.GPUCompute : BackendType.CPU;
            _encoder = new Worker(encoder, backend);
            _denoiser = new Worker(denoiser, backend);
            int b = BatchCapacity;
            _cond = NewInput(layout.condition, b, ref _condIn);
            _state = NewInput(layout.state, b, ref _stateIn);
            _noisy = NewInput(layout.noisy, b, ref _noisyIn);
            _step = NewInput(layout.step, b, ref _stepIn);
            _context = NewInput(layout.denoiserContext, b, ref _contextIn);
        }

        static Tensor<float> NewInput(TensorSpec spec, int batch, ref NativeArray<float> staging)
        {
            staging = new NativeArray<float>(spec.Length(batch), Allocator.Persistent, NativeArrayOptions.ClearMemory);
            return new Tensor<float>(new TensorShape(batch, spec.width), true);
        }

        /// <summary>
        /// Loads both graphs and checks them against the manifest's layout: every input by name, float32,
        /// [batch, width] with a dynamic batch or 1, every output by name, nothing extra. False with one sentence
        /// in <paramref name="error"/> (a missing asset, a wrong name or size) and nothing left allocated.
        /// Runs one warm-up call of each graph, so the first frame does not pay for it.
        /// </summary>
        public static bool TryCreate(ModelAsset encoder, ModelAsset denoiser, MotionTensorLayout layout, InferenceDevice device,
            out SentisMotionModel model, out string error)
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
                model = new SentisMotionModel(layout, device);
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

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            input.Slice(0, InputSize).CopyTo(_condIn.AsSpan());
            state.Slice(0, StateSize).CopyTo(_stateIn.AsSpan());
            _cond.Upload(_condIn);
            _state.Upload(_stateIn);
            _encoder.SetInput(_layout.condition.name, _cond);
            _encoder.SetInput(_layout.state.name, _state);
            _encoder.Schedule();
            Read(_encoder, _layout.context.name, context.Slice(0, ContextSize));
            Read(_encoder, _layout.stateOut.name, nextState.Slice(0, StateSize));
        }

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            noisy.Slice(0, SampleSize).CopyTo(_noisyIn.AsSpan());
            condition.Slice(0, ContextSize).CopyTo(_contextIn.AsSpan());
            _stepIn.AsSpan()[0] = step;
            _noisy.Upload(_noisyIn);
            _step.Upload(_stepIn);
            _context.Upload(_contextIn);
            _denoiser.SetInput(_layout.noisy.name, _noisy);
            _denoiser.SetInput(_layout.step.name, _step);
            _denoiser.SetInput(_layout.denoiserContext.name, _context);
            _denoiser.Schedule();
            Read(_denoiser, _layout.clean.name, clean.Slice(0, SampleSize));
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
            _cond?.Dispose();
            _state?.Dispose();
            _noisy?.Dispose();
            _step?.Dispose();
            _context?.Dispose();
            if (_condIn.IsCreated) _condIn.Dispose();
            if (_stateIn.IsCreated) _stateIn.Dispose();
            if (_noisyIn.IsCreated) _noisyIn.Dispose();
            if (_stepIn.IsCreated) _stepIn.Dispose();
            if (_contextIn.IsCreated) _contextIn.Dispose();
        }
    }
}
