using System;
using System.Collections.Generic;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>
    /// A recurrent encoder whose behaviour the tests can predict: the state counts ticks (each element + 1) and the
    /// context is the condition's first floats plus the count, so resets and the data flow are visible.
    /// </summary>
    sealed class CountingEncoder : IRecurrentEncoder
    {
        public int InputSize { get; set; } = ConditionLayout.Size;
        public int StateSize { get; set; } = 4;
        public int ContextSize { get; set; } = 3;
        public int Calls;
        public bool EmitNaN;
        public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
        {
            Calls++;
            for (int i = 0; i < StateSize; i++) nextState[i] = EmitNaN ? float.NaN : state[i] + 1f;
            for (int i = 0; i < ContextSize; i++) context[i] = input[i] + state[0];
        }
    }

    /// <summary>
    /// Knows the clean normalised sample (a fixed vector, or <see cref="PoseFromContext"/> of the context) and
    /// records the first noisy input of every tick, so the noise stream can be checked against Pcg32.
    /// </summary>
    sealed class OracleDenoiser : IDenoiser
    {
        public int SampleSize { get; set; } = 125;
        public int ConditionSize { get; set; } = 3;
        public float[] Clean = new float[125];
        public readonly List<float[]> FirstInputs = new List<float[]>();
        public readonly List<int> Steps = new List<int>();
        public bool RecordInputs;
        public bool RecordSteps = true;
        public bool EmitNaN;
        public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
        {
            if (RecordSteps) Steps.Add(step);
            if (RecordInputs && step == 999) FirstInputs.Add(noisy.ToArray());
            Clean.AsSpan().CopyTo(clean);
            if (EmitNaN) clean[7] = float.NaN;
        }
    }
}
