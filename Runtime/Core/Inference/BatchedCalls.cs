using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Calls of an <see cref="IBatchedMotionModel"/> over any number of packed rows, split into calls of at most
    /// <see cref="IBatchedMotionModel.MaxBatch"/> rows (a backend with a fixed capacity, e.g. Sentis tensors made
    /// for N avatars, still serves a larger batch).
    /// </summary>
    internal static class BatchedCalls
    {
        public static void Step(IBatchedMotionModel model, int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state,
            Span<float> nextState, Span<float> context)
        {
            int most = Math.Max(1, model.MaxBatch);
            int inW = model.InputSize, stW = model.StateSize, ctxW = model.ContextSize;
            for (int r = 0; r < batch; r += most)
            {
                int n = Math.Min(most, batch - r);
                model.StepBatch(n, input.Slice(r * inW, n * inW), state.Slice(r * stW, n * stW),
                    nextState.Slice(r * stW, n * stW), context.Slice(r * ctxW, n * ctxW));
            }
        }

        public static void Denoise(IBatchedMotionModel model, int batch, ReadOnlySpan<float> noisy, int step,
            ReadOnlySpan<float> context, Span<float> clean)
        {
            int most = Math.Max(1, model.MaxBatch);
            int xW = model.SampleSize, ctxW = model.ContextSize;
            for (int r = 0; r < batch; r += most)
            {
                int n = Math.Min(most, batch - r);
                model.DenoiseBatch(n, noisy.Slice(r * xW, n * xW), step, context.Slice(r * ctxW, n * ctxW), clean.Slice(r * xW, n * xW));
            }
        }
    }
}
