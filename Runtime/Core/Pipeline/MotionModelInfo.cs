using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The parts of egomdm.json that the per-frame pipeline needs beside the two networks: sampling mode, the
    /// sample normalisation (x = x_norm * std + mean) and the default number of DDIM steps. Backends fill it from
    /// the manifest (<see cref="ModelManifest.ToModelInfo"/>), which the core parses itself so that Unity and the CLI read it alike.
    /// </summary>
    public sealed class MotionModelInfo
    {
        public MotionModelMode Mode;
        public float[] SampleMean;
        public float[] SampleStd;
        public int DefaultSamplingSteps = 5;
        public int TrainingSteps = 1000;

        public MotionModelInfo(MotionModelMode mode, float[] sampleMean, float[] sampleStd, int defaultSamplingSteps, int trainingSteps)
        {
            Mode = mode;
            SampleMean = sampleMean;
            SampleStd = sampleStd;
            DefaultSamplingSteps = defaultSamplingSteps;
            TrainingSteps = trainingSteps;
        }

        /// <summary>Unit normalisation: the sample is used as the network emits it (tests, oracle denoisers).</summary>
        public static MotionModelInfo Identity(int sampleSize, MotionModelMode mode = MotionModelMode.Diffusion)
        {
            var mean = new float[sampleSize];
            var std = new float[sampleSize];
            for (int i = 0; i < sampleSize; i++) std[i] = 1f;
            return new MotionModelInfo(mode, mean, std, 5, 1000);
        }
    }
}
