using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The K sampling timesteps of model.md: tau_k = floor((k+1) * T / K) - 1, k = 0..K-1, so the last one is
    /// always T-1 and they are evenly spread (K = 5, T = 1000: 199, 399, 599, 799, 999).
    /// </summary>
    internal static class DdimTimesteps
    {
        /// <summary>K clamped to [1, T]: fewer than one step is meaningless, more than T would repeat steps.</summary>
        public static int ClampSteps(int k, int trainingSteps)
        {
            if (k < 1) return 1;
            return k > trainingSteps ? trainingSteps : k;
        }

        /// <summary>tau_k in exact integer arithmetic (no float floor to disagree with the trainer).</summary>
        public static int Tau(int k, int sampleSteps, int trainingSteps) =>
            (int)((long)(k + 1) * trainingSteps / sampleSteps) - 1;

        /// <summary>Writes the <c>min(K, destination.Length)</c> first timesteps (K clamped); returns how many.</summary>
        public static int Fill(int sampleSteps, int trainingSteps, Span<int> destination)
        {
            int k = ClampSteps(sampleSteps, trainingSteps);
            int n = System.Math.Min(k, destination.Length);
            for (int i = 0; i < n; i++) destination[i] = Tau(i, k, trainingSteps);
            return n;
        }
    }
}
