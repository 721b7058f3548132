using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The interface of the two exported graphs (model.md), with a batch dimension, as every backend binds it
    /// (ONNX Runtime in the .NET tools, Sentis / Inference Engine in Unity):
    /// encoder <c>cond</c> [B, 69], <c>h</c> [B, hidden] -> <c>ctx</c> [B, ctx_dim], <c>h_out</c> [B, hidden];
    /// denoiser <c>x_t</c> [B, 125], <c>t</c> [B, 1], <c>ctx</c> [B, ctx_dim] -> <c>x0</c> [B, 125].
    /// <c>t</c> is float32 holding the integer training step (0..T-1), as the export declares it.
    /// Widths come from egomdm.json; the names are fixed by the export.
    /// </summary>
    public sealed class MotionTensorLayout
    {
        public const string EncoderConditionName = "cond", EncoderStateName = "h";
        public const string EncoderContextName = "ctx", EncoderStateOutName = "h_out";
        public const string DenoiserSampleName = "x_t", DenoiserStepName = "t", DenoiserContextName = "ctx";
        public const string DenoiserCleanName = "x0";
        /// <summary>Width of <c>t</c>: one step per batch row.</summary>
        public const int StepWidth = 1;

        public readonly TensorSpec condition, state, context, stateOut;
        public readonly TensorSpec noisy, step, denoiserContext, clean;

        public MotionTensorLayout(int conditionSize, int stateSize, int contextSize, int sampleSize)
        {
            condition = new TensorSpec(EncoderConditionName, conditionSize);
            state = new TensorSpec(EncoderStateName, stateSize);
            context = new TensorSpec(EncoderContextName, contextSize);
            stateOut = new TensorSpec(EncoderStateOutName, stateSize);
            noisy = new TensorSpec(DenoiserSampleName, sampleSize);
            step = new TensorSpec(DenoiserStepName, StepWidth);
            denoiserContext = new TensorSpec(DenoiserContextName, contextSize);
            clean = new TensorSpec(DenoiserCleanName, sampleSize);
        }

        public int ConditionSize => condition.width;
        public int StateSize => state.width;
        public int ContextSize => context.width;
        public int SampleSize => noisy.width;

        /// <summary>The encoder's inputs, in the export's order.</summary>
        public TensorSpec[] EncoderInputs() => new[] { condition, state };
        public TensorSpec[] EncoderOutputs() => new[] { context, stateOut };
        /// <summary>The denoiser's inputs, in the export's order.</summary>
        public TensorSpec[] DenoiserInputs() => new[] { noisy, step, denoiserContext };
        public TensorSpec[] DenoiserOutputs() => new[] { clean };

        /// <summary>Null when the sizes fit the core's contract (69 condition floats, 125 sample floats, positive
        /// state and context), else what differs.</summary>
        public string CheckContract()
        {
            if (ConditionSize != ConditionLayout.Size) return $"the model takes {ConditionSize} condition floats, the signals give {ConditionLayout.Size}.";
            if (SampleSize != SampleLayout.Size) return $"the model produces {SampleSize} sample floats, the decoder reads {SampleLayout.Size}.";
            if (StateSize <= 0 || ContextSize <= 0) return "the model's hidden and context sizes must be positive.";
            return null;
        }
    }
}
