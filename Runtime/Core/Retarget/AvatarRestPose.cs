using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// A humanoid avatar's rest pose as the retargeting reads it: for each body joint (indexed like
    /// <see cref="HumanoidMap"/>: joint j drives the Mecanim bone <c>HumanoidMap.BoneName(j)</c>) the bone's rest
    /// position and rotation in the avatar root's space, or its absence. Blittable; a joint nobody set is absent.
    /// </summary>
    [Serializable]
    public unsafe struct AvatarRestPose
    {
        fixed float _position[Skeleton.JointCount * 3];
        fixed float _rotation[Skeleton.JointCount * 4];
        fixed byte _has[Skeleton.JointCount];

        /// <summary>The avatar bone's rest pose in the avatar root's space (m; the avatar's floor at y = 0).</summary>
        public void SetBone(int joint, Vec3 position, Quat rotation)
        {
            if ((uint)joint >= Skeleton.JointCount) return;
            _position[3 * joint] = position.x; _position[3 * joint + 1] = position.y; _position[3 * joint + 2] = position.z;
            _rotation[4 * joint] = rotation.x; _rotation[4 * joint + 1] = rotation.y;
            _rotation[4 * joint + 2] = rotation.z; _rotation[4 * joint + 3] = rotation.w;
            _has[joint] = 1;
        }

        /// <summary>An optional bone the avatar lacks (UpperChest, Chest, Neck, Shoulders, Toes).</summary>
        public void SetMissing(int joint)
        {
            if ((uint)joint >= Skeleton.JointCount) return;
            _has[joint] = 0;
        }

        public readonly bool Has(int joint) => (uint)joint < Skeleton.JointCount && _has[joint] != 0;

        public readonly Vec3 Position(int joint) =>
            Has(joint) ? new Vec3(_position[3 * joint], _position[3 * joint + 1], _position[3 * joint + 2]) : Vec3.Zero;

        public readonly Quat Rotation(int joint) =>
            Has(joint) ? new Quat(_rotation[4 * joint], _rotation[4 * joint + 1], _rotation[4 * joint + 2], _rotation[4 * joint + 3]) : Quat.Identity;

        /// <summary>
        /// Whether the joint may be absent: Mecanim's optional body bones (Chest, UpperChest, Neck, the Shoulders and
        /// the Toes). Every other joint is required.
        /// </summary>
        public static bool IsOptional(int joint) =>
            joint == (int)Joint.Spine2 || joint == (int)Joint.Spine3 || joint == (int)Joint.Neck
            || joint == (int)Joint.LeftCollar || joint == (int)Joint.RightCollar
            || joint == (int)Joint.LeftFoot || joint == (int)Joint.RightFoot;
    }
}
