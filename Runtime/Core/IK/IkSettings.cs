using System;

namespace EgoMDM.Core
{
    /// <summary>IK tuning for the four limbs; <see cref="Default"/> is what the trainer's decoder mirrors.</summary>
    [Serializable]
    public struct IkSettings
    {
        public LimbSettings leftArm;
        public LimbSettings rightArm;
        public LimbSettings leftLeg;
        public LimbSettings rightLeg;

        public static IkSettings Default => new IkSettings
        {
            leftArm = LimbSettings.Default,
            rightArm = LimbSettings.Default,
            leftLeg = LimbSettings.Default,
            rightLeg = LimbSettings.Default,
        };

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
