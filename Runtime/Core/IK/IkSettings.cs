using System;

namespace EgoMDM.Core
{
    /// <summary>IK tuning for the four limbs and the head anchor; <see cref="Default"/> is what the trainer's
    /// decoder mirrors.</summary>
    [Serializable]
    public struct IkSettings
    {
        public LimbSettings leftArm;
        public LimbSettings rightArm;
        public LimbSettings leftLeg;
        public LimbSettings rightLeg;

        /// <summary>How far the torso moves so that its head joint meets the HMD's (<see cref="HeadAnchor"/>), 0..1
        /// (default 1: the avatar's head is where the headset is; 0: where the network put it). The legs keep their
        /// targets, so the knees absorb the difference. On the held-out styles this halves the head's error and
        /// lowers MPJPE by about 1 cm (model.md, decoding step 2b).</summary>
        public float headAnchorWeight;

        public const float DefaultHeadAnchorWeight = 1f;

        public static IkSettings Default => new IkSettings
        {
            leftArm = LimbSettings.Default,
            rightArm = LimbSettings.Default,
            leftLeg = LimbSettings.Default,
            rightLeg = LimbSettings.Default,
            headAnchorWeight = DefaultHeadAnchorWeight,
        };

        /// <summary>True for the all-zero value (<c>default(IkSettings)</c>, a fresh serialised field): it means
        /// <see cref="Default"/>, as for <see cref="LimbSettings.IsUnset"/>.</summary>
        public readonly bool IsUnset => leftArm.IsUnset && rightArm.IsUnset && leftLeg.IsUnset && rightLeg.IsUnset &&
                                        headAnchorWeight == 0f;

        /// <summary>The head anchor weight the decoder uses: the default for an unset value or a non-finite weight,
        /// else clamped to [0, 1].</summary>
        public readonly float SanitizedHeadAnchorWeight =>
            IsUnset || !float.IsFinite(headAnchorWeight) ? DefaultHeadAnchorWeight : Math.Clamp(headAnchorWeight, 0f, 1f);

        public readonly LimbSettings Get(Limb limb)
        {
            switch (limb)
            {
                case Limb.LeftArm: return leftArm;
                case Limb.RightArm: return rightArm;
                case Limb.LeftLeg: return leftLeg;
                default: return rightLeg;
            }
        }
    }
}
