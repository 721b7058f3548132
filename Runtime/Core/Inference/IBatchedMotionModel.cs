using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Both EgoMDM graphs over many avatars at once (model.md, "ONNX interface": every tensor is [batch, width]).
    /// Buffers hold <c>batch</c> packed rows, row-major: row r of <c>input</c> is
    /// <c>input[r * InputSize .. (r + 1) * InputSize)</c>. Which avatar sits in which row is the caller's business
    /// (<see cref="BodyTrackerBatch"/> packs its active slots); a backend only sees contiguous rows, so an empty
    /// slot costs nothing. Row r of an output depends only on row r of the inputs. Callers own every buffer, so a
    /// call allocates nothing once the backend has seen that batch size.
    /// </summary>
    public interface IBatchedMotionModel
    {
        int InputSize { get; }
        int StateSize { get; }
        int ContextSize { get; }
        int SampleSize { get; }

        /// <summary>Most rows one call takes; a caller with more splits them into several calls.</summary>
        int MaxBatch { get; }

        /// <summary>One recurrent step of <paramref name="batch"/> rows: [batch x InputSize] and
        /// [batch x StateSize] in, [batch x StateSize] and [batch x ContextSize] out.</summary>
        void StepBatch(int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context);

        /// <summary>One denoiser call of <paramref name="batch"/> rows, every row at training step
        /// <paramref name="step"/> (the DDIM steps of a batch advance together): [batch x SampleSize] and
        /// [batch x ContextSize] in, [batch x SampleSize] out.</summary>
        void DenoiseBatch(int batch, ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> context, Span<float> clean);
    }
}
