using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// The Mecanim bones the 22 body joints drive (<see cref="HumanoidMap"/>), and which of them a humanoid may lack:
    /// Mecanim itself treats UpperChest, Chest, Neck, the shoulders and the toes as optional.
    /// </summary>
    public static class HumanoidBones
    {
        static readonly HumanBodyBones[] s_Bones = Parse();

        /// <summary>The <see cref="HumanBodyBones"/> of a joint (0..21).</summary>
        public static HumanBodyBones Of(int joint) => s_Bones[joint];

        /// <summary>Whether Mecanim lets a humanoid avatar leave this joint's bone unmapped: the core's rule
        /// (<see cref="AvatarRestPose.IsOptional"/>), which the retargeting applies too.</summary>
        public static bool IsOptional(int joint) => AvatarRestPose.IsOptional(joint);

        static HumanBodyBones[] Parse()
        {
            var bones = new HumanBodyBones[Skeleton.JointCount];
            for (int j = 0; j < bones.Length; j++)
                bones[j] = (HumanBodyBones)Enum.Parse(typeof(HumanBodyBones), HumanoidMap.BoneName(j));
            return bones;
        }
    }
}
