// Placeholder (replaced by the core-unity engineer at merge): the contract's signatures only.
using System;

namespace EgoMDM.Core
{
    public struct HumanoidRetarget
    {
        AvatarRestPose _rest;
        float _height;

        public static bool TryCreate(in AvatarRestPose rest, out HumanoidRetarget retarget, out string error)
        {
            retarget = new HumanoidRetarget { _rest = rest, _height = rest.Position(15).y };
            error = null;
            return true;
        }

        public readonly float AvatarHeight => _height;

        public readonly void Apply(in BodyPose pose, in BodyShape user, RetargetMode mode, Span<Quat> boneRotations,
            out Vec3 hipsPosition, out float avatarScale)
        {
            for (int j = 0; j < boneRotations.Length && j < Skeleton.JointCount; j++)
                boneRotations[j] = pose.GlobalRotation(j) * _rest.Rotation(j);
            hipsPosition = pose.Position(0);
            avatarScale = 1f;
        }
    }
}
