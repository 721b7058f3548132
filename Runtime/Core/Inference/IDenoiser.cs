using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The diffusion denoiser (model.md, egomdm_denoiser.onnx): predicts the clean normalised sample x0 from a noisy
    /// sample x_t at training step <c>step</c>, given the recurrent encoder's context. Backends (ONNX Runtime,
    /// Sentis, test oracles) implement it; callers own every buffer so a call allocates nothing.
    /// </summary>
    public interface IDenoiser
    {
        /// <summary>Floats per sample (125 for the EgoMDM layout).</summary>
        int SampleSize { get; }
        /// <summary>Floats of the context it expects (the encoder's ContextSize).</summary>
        int ConditionSize { get; }
        void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean);
    }
}
