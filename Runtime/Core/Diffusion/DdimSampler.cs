using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Deterministic DDIM (eta = 0) over K of the schedule's steps with an x0-predicting denoiser (model.md,
    /// "DDIM sampling"). Works in place on caller buffers, so a per-frame call allocates nothing.
    /// </summary>
    internal static class DdimSampler
    {
        /// <summary>
        /// Fills <paramref name="noise"/> with N(0, 1) values, one <see cref="Pcg32.NextGaussian"/> per element in
        /// order (frame after frame), as the trainer's predict_sequence does.
        /// </summary>
        public static void FillNoise(ref Pcg32 rng, Span<float> noise)
        {
            for (int i = 0; i < noise.Length; i++) noise[i] = (float)rng.NextGaussian();
        }

        /// <summary>
        /// Runs K DDIM steps from the initial noise in <paramref name="noiseInOut"/> (overwritten: it holds x_t as
        /// sampling proceeds) and writes the final x0 to <paramref name="result"/>. For i = K-1..0:
        /// x0 = D(x, tau_i); if i &gt; 0: eps = (x - sqrt(aB_i) x0) / sqrt(1 - aB_i),
        /// x = sqrt(aB_{i-1}) x0 + sqrt(1 - aB_{i-1}) eps. K is clamped to [1, T].
        /// Returns false (result zeroed, denoiser not called) when the buffers are shorter than the denoiser's
        /// sample, the condition is shorter than its ConditionSize, or the schedule is not created; an
        /// always-defined output is the documented fallback.
        /// </summary>
        public static bool Sample(IDenoiser denoiser, in DiffusionSchedule schedule, int sampleSteps,
            ReadOnlySpan<float> condition, Span<float> noiseInOut, Span<float> result)
        {
            int size = denoiser == null ? 0 : denoiser.SampleSize;
            if (denoiser == null || !schedule.IsCreated || noiseInOut.Length < size || result.Length < size
                || condition.Length < denoiser.ConditionSize)
            {
                result.Clear();
                return false;
            }
            Span<float> x = noiseInOut.Slice(0, size);
            Span<float> x0 = result.Slice(0, size);
            int trainingSteps = schedule.Steps;
            int k = DdimTimesteps.ClampSteps(sampleSteps, trainingSteps);
            for (int i = k - 1; i >= 0; i--)
            {
                int tau = DdimTimesteps.Tau(i, k, trainingSteps);
                denoiser.Denoise(x, tau, condition, x0);
                if (i == 0) break;
                int prev = DdimTimesteps.Tau(i - 1, k, trainingSteps);
                double a = schedule.SqrtAlphaBar(tau), s = schedule.SqrtOneMinusAlphaBar(tau);
                double aPrev = schedule.SqrtAlphaBar(prev), sPrev = schedule.SqrtOneMinusAlphaBar(prev);
                for (int j = 0; j < size; j++)
                {
                    double eps = (x[j] - a * x0[j]) / s;
                    x[j] = (float)(aPrev * x0[j] + sPrev * eps);
                }
            }
            return true;
        }

        /// <summary>
        /// A regression model's single call (model.md: x = 0, t = 0). <paramref name="zeroScratch"/> is cleared and
        /// passed as the input; returns false (result zeroed) on short buffers.
        /// </summary>
        public static bool Regress(IDenoiser denoiser, ReadOnlySpan<float> condition, Span<float> zeroScratch, Span<float> result)
        {
            int size = denoiser == null ? 0 : denoiser.SampleSize;
            if (denoiser == null || zeroScratch.Length < size || result.Length < size || condition.Length < denoiser.ConditionSize)
            {
                result.Clear();
                return false;
            }
            zeroScratch.Slice(0, size).Clear();
            denoiser.Denoise(zeroScratch.Slice(0, size), 0, condition, result.Slice(0, size));
            return true;
        }
    }
}
