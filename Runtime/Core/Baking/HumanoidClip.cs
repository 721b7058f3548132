using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// A humanoid avatar's motion baked from a replay's poses (<see cref="HumanoidBake"/>): per frame the bone
    /// rotations <see cref="HumanoidRetarget.Apply"/> gives (avatar root space, 22 per frame in joint order, identity
    /// for bones the avatar lacks), the hips position in the avatar root's space and the avatar's scale.
    /// </summary>
    public sealed class HumanoidClip
    {
        public int FrameCount;
        public float FrameRate;
        /// <summary>FrameCount * 22, frame f's bone j at [f * 22 + j].</summary>
        public Quat[] BoneRotations = Array.Empty<Quat>();
        public Vec3[] HipsPositions = Array.Empty<Vec3>();
        public float[] AvatarScales = Array.Empty<float>();
        /// <summary>Whether the avatar has each of the 22 joints' bones (the others are not animated).</summary>
        public bool[] HasBone = new bool[Skeleton.JointCount];

        /// <summary>The rotation curve of one bone (a copy, one per frame).</summary>
        public Quat[] BoneCurve(int joint)
        {
            if ((uint)joint >= Skeleton.JointCount) throw new ArgumentOutOfRangeException(nameof(joint));
            var curve = new Quat[FrameCount];
            for (int f = 0; f < FrameCount; f++) curve[f] = BoneRotations[f * Skeleton.JointCount + joint];
            return curve;
        }
    }
}
