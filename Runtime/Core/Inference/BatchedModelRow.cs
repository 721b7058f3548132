using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One avatar's view of an <see cref="IBatchedMotionModel"/>: the single-avatar interfaces as calls of one row,
    /// so a tracker of a <see cref="BodyTrackerBatch"/> still runs on its own (<see cref="BodyTracker.Update"/>)
    /// through the shared model.
    /// </summary>
    public sealed class BatchedModelRow : IRecurrentEncoder, IDenoiser
    {
        readonly IBatchedMotionModel _model;

        public BatchedModelRow(IBatchedMotionModel model)
        {
            _model = model ?? throw new ArgumentNullException(nameof(model));
        }

        public IBatchedMotionModel Model => _model;
        public int InputSize => _model.InputSize;
        public int StateSize => _model.StateSize;
        public int ContextSize => _model.ContextSize;
        public int SampleSize => _model.SampleSize;
        int IDenoiser.ConditionSize => _model.ContextSize;

        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context) =>
            _model.StepBatch(1, input, state, nextState, context);

        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean) =>
            _model.DenoiseBatch(1, noisy, step, condition, clean);
    }
}
