// Placeholder (replaced by the core-unity engineer at merge): the contract's signatures only.
namespace EgoMDM.Core
{
    public unsafe struct AvatarRestPose
    {
        fixed float _positions[Skeleton.JointCount * 3];
        fixed float _rotations[Skeleton.JointCount * 4];
        fixed bool _has[Skeleton.JointCount];

        public void SetBone(int joint, Vec3 position, Quat rotation)
        {
            _positions[3 * joint] = position.x; _positions[3 * joint + 1] = position.y; _positions[3 * joint + 2] = position.z;
            _rotations[4 * joint] = rotation.x; _rotations[4 * joint + 1] = rotation.y;
            _rotations[4 * joint + 2] = rotation.z; _rotations[4 * joint + 3] = rotation.w;
            _has[joint] = true;
        }

        public void SetMissing(int joint) => _has[joint] = false;

        public readonly bool Has(int joint) => _has[joint];

        public readonly Vec3 Position(int joint) =>
            new Vec3(_positions[3 * joint], _positions[3 * joint + 1], _positions[3 * joint + 2]);

        public readonly Quat Rotation(int joint) =>
            new Quat(_rotations[4 * joint], _rotations[4 * joint + 1], _rotations[4 * joint + 2], _rotations[4 * joint + 3]);
    }
}
