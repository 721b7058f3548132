using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One step of the unidirectional recurrent encoder (model.md, egomdm_encoder.onnx): consumes this tick's
    /// 69-float condition and the previous hidden state, yields the next state and the denoiser's context.
    /// The state starts at zeros; callers reset it to zeros on a teleport.
    /// </summary>
    public interface IRecurrentEncoder
    {
        int InputSize { get; }
        int StateSize { get; }
        int ContextSize { get; }
        void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context);
    }
}
