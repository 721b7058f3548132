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
        /// <summary>Soft reach as a fraction of the limb's length, [0, 0.5] (arms 0, legs 0.01): the last stretch
        /// of the reach eases in exponentially instead of stopping at the cap (<see cref="LimbIK.SoftReach"/>). Near
        /// full extension a millimetre of target motion swings the mid joint by centimetres; easing the reach there
        /// takes that tremor out of knees that are nearly straight. 0 is the hard cap.</summary>
        public float softness;

        public const float DefaultTargetWeight = 1f;
        public const float DefaultMinBendDegrees = 0f;
        public const float DefaultMaxBendDegrees = 175f;
        public const float DefaultMaxReach = 0.9999f;
        public const float DefaultSoftness = 0f;
        /// <summary>The legs' softness: enough easing to calm a nearly straight knee, little enough that the
        /// eased ankles stay on the floor (the trials per value: the model card, "Kept as the legs' soft reach").
        /// Arms keep 0: their wrists belong at the tracked controllers, and any easing moves them off.</summary>
        public const float DefaultLegSoftness = 0.01f;
        public const float MaxSoftness = 0.5f;

        public LimbSettings(float targetWeight, float minBendDegrees, float maxBendDegrees, float maxReach,
            float softness = DefaultSoftness)
        {
            this.targetWeight = targetWeight;
            this.minBendDegrees = minBendDegrees;
            this.maxBendDegrees = maxBendDegrees;
            this.maxReach = maxReach;
            this.softness = softness;
        }

        /// <summary>The arms' defaults, and what <see cref="LimbIK"/> takes an unset value for.</summary>
        public static LimbSettings Default =>
            new LimbSettings(DefaultTargetWeight, DefaultMinBendDegrees, DefaultMaxBendDegrees, DefaultMaxReach);

        /// <summary>The legs' defaults: <see cref="Default"/> with <see cref="DefaultLegSoftness"/>.</summary>
        public static LimbSettings LegDefault =>
            new LimbSettings(DefaultTargetWeight, DefaultMinBendDegrees, DefaultMaxBendDegrees, DefaultMaxReach,
                DefaultLegSoftness);

        /// <summary><see cref="LegDefault"/> for a leg, <see cref="Default"/> for an arm.</summary>
        public static LimbSettings DefaultFor(Limb limb) =>
            limb == Limb.LeftLeg || limb == Limb.RightLeg ? LegDefault : Default;

        /// <summary>True for the all-zero value (<c>default(LimbSettings)</c>, a fresh serialised field).</summary>
        public readonly bool IsUnset => targetWeight == 0f && minBendDegrees == 0f && maxBendDegrees == 0f && maxReach == 0f
                                        && softness == 0f;

        /// <summary><see cref="Sanitized(in LimbSettings)"/> with <see cref="Default"/> as the defaults.</summary>
        public readonly LimbSettings Sanitized() => Sanitized(Default);

        /// <summary>
        /// The values the solver uses: the all-zero value (<see cref="IsUnset"/>) means <paramref name="defaults"/>,
        /// because a zero-initialised struct would otherwise fold every limb; a non-finite field takes the defaults'
        /// value; targetWeight is clamped to [0, 1], the bends to [0, 180] (a minimum above the maximum is lowered
        /// to it), maxReach to [1e-3, 1] and softness to [0, <see cref="MaxSoftness"/>].
        /// </summary>
        public readonly LimbSettings Sanitized(in LimbSettings defaults)
        {
            if (IsUnset) return defaults;
            float w = float.IsFinite(targetWeight) ? Math.Clamp(targetWeight, 0f, 1f) : defaults.targetWeight;
            float hi = float.IsFinite(maxBendDegrees) ? Math.Clamp(maxBendDegrees, 0f, 180f) : defaults.maxBendDegrees;
            float lo = float.IsFinite(minBendDegrees) ? Math.Clamp(minBendDegrees, 0f, 180f) : defaults.minBendDegrees;
            if (lo > hi) lo = hi;
            float reach = float.IsFinite(maxReach) ? Math.Clamp(maxReach, 1e-3f, 1f) : defaults.maxReach;
            float soft = float.IsFinite(softness) ? Math.Clamp(softness, 0f, MaxSoftness) : defaults.softness;
            return new LimbSettings(w, lo, hi, reach, soft);
        }
    }
}
