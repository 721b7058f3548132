using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Parameters of the optional output filter (<see cref="SampleFilter"/>, model.md decoding step 0b): a One Euro
    /// filter (Casiez, Roussel and Vogel 2012) per channel of the decoded sample, a first-order low-pass whose cutoff
    /// rises with the channel's speed, so slow motion is smoothed hard and fast motion follows with little lag.
    /// The controllers themselves are not filtered, so the hands still meet them.
    /// </summary>
    [Serializable]
    public struct OutputFilterSettings
    {
        /// <summary>Whether the filter runs (default off; the trade-off per setting: the model card, "Output
        /// filter").</summary>
        public bool enabled;
        /// <summary>Cutoff frequency for a channel at rest, Hz (&gt; 0): lower smooths more and lags more.</summary>
        public float minCutoff;
        /// <summary>How fast the cutoff rises with the channel's filtered speed, Hz per (unit/s) (&gt;= 0): higher lags
        /// less in fast motion and smooths it less.</summary>
        public float beta;
        /// <summary>Cutoff of the low-pass on the speed estimate itself, Hz (&gt; 0).</summary>
        public float derivativeCutoff;

        // The parameters enabling the filter gives: the best trade-off measured on held-out sessions (the model
        // card, "Output filter").
        public const float DefaultMinCutoff = 4f;
        public const float DefaultBeta = 20f;
        public const float DefaultDerivativeCutoff = 1f;
        public const bool DefaultEnabled = false;
        /// <summary>Largest cutoff accepted, Hz: above the 30 Hz Nyquist limit of the 60 Hz tick the filter does
        /// nothing anyway.</summary>
        public const float MaxCutoff = 1000f;
        public const float MaxBeta = 1000f;

        public OutputFilterSettings(bool enabled, float minCutoff, float beta, float derivativeCutoff)
        {
            this.enabled = enabled;
            this.minCutoff = minCutoff;
            this.beta = beta;
            this.derivativeCutoff = derivativeCutoff;
        }

        public static OutputFilterSettings Default =>
            new OutputFilterSettings(DefaultEnabled, DefaultMinCutoff, DefaultBeta, DefaultDerivativeCutoff);

        /// <summary>True for the all-zero value (a fresh serialised field): it means <see cref="Default"/>.</summary>
        public readonly bool IsUnset => !enabled && minCutoff == 0f && beta == 0f && derivativeCutoff == 0f;

        /// <summary>What the filter uses: <see cref="Default"/> for an unset value; each parameter that is not finite
        /// or out of range (cutoffs in (0, <see cref="MaxCutoff"/>], beta in [0, <see cref="MaxBeta"/>]) replaced by
        /// its default (a cutoff or beta above its maximum is clamped to it).</summary>
        public readonly OutputFilterSettings Sanitized()
        {
            if (IsUnset) return Default;
            return new OutputFilterSettings(enabled,
                SanitizeCutoff(minCutoff, DefaultMinCutoff),
                float.IsFinite(beta) && beta >= 0f ? Math.Min(beta, MaxBeta) : DefaultBeta,
                SanitizeCutoff(derivativeCutoff, DefaultDerivativeCutoff));
        }

        static float SanitizeCutoff(float v, float fallback) =>
            float.IsFinite(v) && v > 0f ? Math.Min(v, MaxCutoff) : fallback;
    }
}
