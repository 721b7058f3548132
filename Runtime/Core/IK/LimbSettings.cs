using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Tuning of one limb's analytical IK (model.md, decoding steps 3-4). The bend angle is the angle between the
    /// two bones' directions: 0 = straight limb, 180 = folded back onto itself.
    /// </summary>
    [Serializable]
    public struct LimbSettings
    {
        /// <summary>How far an arm's wrist target moves from the network's prediction to the tracked controller's
        /// estimate, 0..1 (default 1). Legs ignore it.</summary>
        public float targetWeight;
        /// <summary>Smallest bend in degrees, 0..180 (default 0): caps the reach at the bend's chord length.</summary>
        public float minBendDegrees;
        /// <summary>Largest bend in degrees, 0..180 (default 175): keeps the limb from folding through itself.</summary>
        public float maxBendDegrees;
        /// <summary>Reach cap as a fraction of the limb's length, (0, 1] (default 0.9999), so a fully stretched
        /// limb keeps a defined bend plane.</summary>
        public float maxReach;

        public const float DefaultTargetWeight = 1f;
        public const float DefaultMinBendDegrees = 0f;
        public const float DefaultMaxBendDegrees = 175f;
        public const float DefaultMaxReach = 0.9999f;

        public LimbSettings(float targetWeight, float minBendDegrees, float maxBendDegrees, float maxReach)
        {
            this.targetWeight = targetWeight;
            this.minBendDegrees = minBendDegrees;
            this.maxBendDegrees = maxBendDegrees;
            this.maxReach = maxReach;
        }

        public static LimbSettings Default =>
            new LimbSettings(DefaultTargetWeight, DefaultMinBendDegrees, DefaultMaxBendDegrees, DefaultMaxReach);

        /// <summary>True for the all-zero value (<c>default(LimbSettings)</c>, a fresh serialised field).</summary>
        public readonly bool IsUnset => targetWeight == 0f && minBendDegrees == 0f && maxBendDegrees == 0f && maxReach == 0f;

        /// <summary>
        /// The values the solver uses: the all-zero value (<see cref="IsUnset"/>) means <see cref="Default"/>, because a
        /// zero-initialised struct would otherwise fold every limb; a non-finite field takes its default; targetWeight
        /// is clamped to [0, 1], the bends to [0, 180] (a minimum above the maximum is lowered to it) and maxReach to
        /// [1e-3, 1].
        /// </summary>
        public readonly LimbSettings Sanitized()
        {
            if (IsUnset) return Default;
            float w = float.IsFinite(targetWeight) ? Math.Clamp(targetWeight, 0f, 1f) : DefaultTargetWeight;
            float hi = float.IsFinite(maxBendDegrees) ? Math.Clamp(maxBendDegrees, 0f, 180f) : DefaultMaxBendDegrees;
            float lo = float.IsFinite(minBendDegrees) ? Math.Clamp(minBendDegrees, 0f, 180f) : DefaultMinBendDegrees;
            if (lo > hi) lo = hi;
            float reach = float.IsFinite(maxReach) ? Math.Clamp(maxReach, 1e-3f, 1f) : DefaultMaxReach;
            return new LimbSettings(w, lo, hi, reach);
        }
    }
}
