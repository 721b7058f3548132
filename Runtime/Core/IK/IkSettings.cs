using System;

namespace EgoMDM.Core
{
    /// <summary>IK tuning for the four limbs, the head anchor, the foot plant and the output filter; <see cref="Default"/> is what the
    /// trainer's decoder mirrors.</summary>
    [Serializable]
    public struct IkSettings
    {
        public LimbSettings leftArm;
        public LimbSettings rightArm;
        public LimbSettings leftLeg;
        public LimbSettings rightLeg;

        /// <summary>How far the torso moves so that its head joint meets the HMD's (<see cref="HeadAnchor"/>), 0..1
        /// (default 1: the avatar's head is where the headset is; 0: where the network put it). The legs keep their
        /// targets, so the knees absorb the difference. The headset is the one device whose place is known
        /// exactly, so meeting it takes out most of the head's error (model.md, decoding step 2b; figures in the
        /// changelog).</summary>
        public float headAnchorWeight;

        public const float DefaultHeadAnchorWeight = 1f;

        /// <summary>How strongly a foot in contact stays where it stood on the previous tick, 0..1 (default 0.5; 0 is
        /// off): each tick the ankle's IK target moves that share of the way back, horizontally, scaled by the
        /// network's contact probability (<see cref="FootPlanter"/>, model.md decoding step 0). It removes most of
        /// the standing foot's tremor at no cost in accuracy (the trials per weight: the model card, "Kept as the
        /// runtime's foot plant"). 1 pins contact feet hard (less sliding, but the body lags behind quick steps).</summary>
        public float footPlantWeight;

        public const float DefaultFootPlantWeight = 0.5f;

        /// <summary>The optional output filter on the decoded sample (<see cref="SampleFilter"/>, model.md decoding
        /// step 0b): a One Euro filter that calms the network's frame-to-frame tremor at the cost of some lag; the
        /// controllers are not filtered, so the hands keep meeting them. Off by default (the trade-off per
        /// setting: the model card, "Output filter").</summary>
        public OutputFilterSettings outputFilter;

        public static IkSettings Default => new IkSettings
        {
            leftArm = LimbSettings.Default,
            rightArm = LimbSettings.Default,
            leftLeg = LimbSettings.LegDefault,
            rightLeg = LimbSettings.LegDefault,
            headAnchorWeight = DefaultHeadAnchorWeight,
            footPlantWeight = DefaultFootPlantWeight,
            outputFilter = OutputFilterSettings.Default,
        };

        /// <summary>True for the all-zero value (<c>default(IkSettings)</c>, a fresh serialised field): it means
        /// <see cref="Default"/>, as for <see cref="LimbSettings.IsUnset"/>.</summary>
        public readonly bool IsUnset => leftArm.IsUnset && rightArm.IsUnset && leftLeg.IsUnset && rightLeg.IsUnset &&
                                        headAnchorWeight == 0f && footPlantWeight == 0f &&
                                        outputFilter.IsUnset;

        /// <summary>The head anchor weight the decoder uses: the default for an unset value or a non-finite weight,
        /// else clamped to [0, 1].</summary>
        public readonly float SanitizedHeadAnchorWeight =>
            IsUnset || !float.IsFinite(headAnchorWeight) ? DefaultHeadAnchorWeight : Math.Clamp(headAnchorWeight, 0f, 1f);

        /// <summary>The foot plant weight the tracker uses: the default for an unset value or a non-finite weight,
        /// else clamped to [0, 1].</summary>
        public readonly float SanitizedFootPlantWeight =>
            IsUnset || !float.IsFinite(footPlantWeight) ? DefaultFootPlantWeight : Math.Clamp(footPlantWeight, 0f, 1f);

        /// <summary>The output filter the tracker uses: the default for an unset value, else
        /// <see cref="OutputFilterSettings.Sanitized"/>.</summary>
        public readonly OutputFilterSettings SanitizedOutputFilter =>
            IsUnset ? OutputFilterSettings.Default : outputFilter.Sanitized();

        /// <summary>The limb's settings as stored; an unset one (<see cref="LimbSettings.IsUnset"/>) is that limb's
        /// defaults (<see cref="LimbSettings.DefaultFor"/>), so arms and legs each keep theirs.</summary>
        public readonly LimbSettings Get(Limb limb)
        {
            LimbSettings s;
            switch (limb)
            {
                case Limb.LeftArm: s = leftArm; break;
                case Limb.RightArm: s = rightArm; break;
                case Limb.LeftLeg: s = leftLeg; break;
                default: s = rightLeg; break;
            }
            return s.IsUnset ? LimbSettings.DefaultFor(limb) : s;
        }
    }
}
