using System;
using EgoMDM.Core;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Stands in front of an encoder and a denoiser and moves every float they output by a random relative error
    /// up to a bound: what another backend doing the same float32 arithmetic in another order, or with other
    /// approximations of exp and tanh (Sentis' Burst kernels against ONNX Runtime's), does to the results. It tells how far such rounding carries through the recurrent
    /// state, the sampler and the IK, so that the parity tolerance of the Unity runtime can be set from it.
    /// </summary>
    sealed class RoundingNoiseModel : IRecurrentEncoder, IDenoiser
    {
        readonly IRecurrentEncoder _encoder;
        readonly IDenoiser _denoiser;
        readonly float _relative;
        Pcg32 _random;

        /// <param name="relative">the largest move, relative to the value (float32's precision is 6e-8)</param>
        public RoundingNoiseModel(IRecurrentEncoder encoder, IDenoiser denoiser, float relative, ulong seed)
        {
            _encoder = encoder;
            _denoiser = denoiser;
            _relative = relative;
            _random = new Pcg32(seed);
        }

        public int InputSize => _encoder.InputSize;
        public int StateSize => _encoder.StateSize;
        public int ContextSize => _encoder.ContextSize;
        public int SampleSize => _denoiser.SampleSize;
        public int ConditionSize => _denoiser.ConditionSize;

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            _encoder.Step(input, state, nextState, context);
            Perturb(nextState);
            Perturb(context);
        }

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            _denoiser.Denoise(noisy, step, condition, clean);
            Perturb(clean);
        }

        void Perturb(Span<float> values)
        {
            for (int i = 0; i < values.Length; i++)
                values[i] *= 1f + _relative * (float)(2.0 * _random.NextDouble() - 1.0);
        }
    }
}
