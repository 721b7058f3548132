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
                Advance(schedule, tau, DdimTimesteps.Tau(i - 1, k, trainingSteps), x, x0);
            }
            return true;
        }

        /// <summary>
        /// <see cref="Sample"/> for <paramref name="batch"/> packed rows of an <see cref="IBatchedMotionModel"/>
        /// (every row at the same step, so each denoiser call serves the whole batch, split at the model's
        /// <see cref="IBatchedMotionModel.MaxBatch"/>). The rows' arithmetic is <see cref="Sample"/>'s, element for
        /// element. The caller sizes the buffers (batch x SampleSize, batch x ContextSize).
        /// </summary>
        public static void SampleBatch(IBatchedMotionModel model, in DiffusionSchedule schedule, int sampleSteps, int batch,
            ReadOnlySpan<float> context, Span<float> noiseInOut, Span<float> result)
        {
            int n = batch * model.SampleSize;
            Span<float> x = noiseInOut.Slice(0, n);
            Span<float> x0 = result.Slice(0, n);
            int trainingSteps = schedule.Steps;
            int k = DdimTimesteps.ClampSteps(sampleSteps, trainingSteps);
            for (int i = k - 1; i >= 0; i--)
            {
                int tau = DdimTimesteps.Tau(i, k, trainingSteps);
                BatchedCalls.Denoise(model, batch, x, tau, context, x0);
                if (i == 0) break;
                Advance(schedule, tau, DdimTimesteps.Tau(i - 1, k, trainingSteps), x, x0);
            }
        }

        /// <summary>A regression model's single call (x = 0, t = 0) for <paramref name="batch"/> packed rows.</summary>
        public static void RegressBatch(IBatchedMotionModel model, int batch, ReadOnlySpan<float> context, Span<float> zeroScratch, Span<float> result)
        {
            int n = batch * model.SampleSize;
            zeroScratch.Slice(0, n).Clear();
            BatchedCalls.Denoise(model, batch, zeroScratch.Slice(0, n), 0, context, result.Slice(0, n));
        }

        /// <summary>One DDIM update from step <paramref name="tau"/> to <paramref name="prev"/> over any number of
        /// samples (x and x0 of equal length): eps = (x - sqrt(aB) x0) / sqrt(1 - aB),
        /// x = sqrt(aB_prev) x0 + sqrt(1 - aB_prev) eps, in double per element.</summary>
        static void Advance(in DiffusionSchedule schedule, int tau, int prev, Span<float> x, ReadOnlySpan<float> x0)
        {
            double a = schedule.SqrtAlphaBar(tau), s = schedule.SqrtOneMinusAlphaBar(tau);
            double aPrev = schedule.SqrtAlphaBar(prev), sPrev = schedule.SqrtOneMinusAlphaBar(prev);
            for (int j = 0; j < x.Length; j++)
            {
                double eps = (x[j] - a * x0[j]) / s;
                x[j] = (float)(aPrev * x0[j] + sPrev * eps);
            }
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
