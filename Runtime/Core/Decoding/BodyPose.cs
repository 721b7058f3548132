using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One decoded frame (model.md, decoding output): 22 local rotations (entry 0 = the pelvis's world rotation),
    /// the root position, 22 world joint positions and rotations, and 4 foot contact probabilities
    /// (L_ankle, R_ankle, L_foot, R_foot). Fixed-size blittable storage, so it can live in Burst jobs and
    /// NativeArrays without managed references.
    /// </summary>
    [Serializable]
    public unsafe struct BodyPose
    {
        public Vec3 rootPosition;

        fixed float _local[Skeleton.JointCount * 4];
        fixed float _positions[Skeleton.JointCount * 3];
        fixed float _global[Skeleton.JointCount * 4];
        fixed float _contacts[SampleLayout.ContactCount];

        public readonly Quat Local(int joint) =>
            new Quat(_local[4 * joint], _local[4 * joint + 1], _local[4 * joint + 2], _local[4 * joint + 3]);

        public void SetLocal(int joint, Quat q)
        {
            _local[4 * joint] = q.x; _local[4 * joint + 1] = q.y; _local[4 * joint + 2] = q.z; _local[4 * joint + 3] = q.w;
        }

        public readonly Vec3 Position(int joint) =>
            new Vec3(_positions[3 * joint], _positions[3 * joint + 1], _positions[3 * joint + 2]);

        public void SetPosition(int joint, Vec3 p)
        {
            _positions[3 * joint] = p.x; _positions[3 * joint + 1] = p.y; _positions[3 * joint + 2] = p.z;
        }

        public readonly Quat GlobalRotation(int joint) =>
            new Quat(_global[4 * joint], _global[4 * joint + 1], _global[4 * joint + 2], _global[4 * joint + 3]);

        public void SetGlobalRotation(int joint, Quat q)
        {
            _global[4 * joint] = q.x; _global[4 * joint + 1] = q.y; _global[4 * joint + 2] = q.z; _global[4 * joint + 3] = q.w;
        }

        /// <summary>Contact probability, index 0..3 (L_ankle, R_ankle, L_foot, R_foot).</summary>
        public readonly float Contact(int index) => _contacts[index];
        public void SetContact(int index, float value) => _contacts[index] = value;

        /// <summary>Copies the local rotations out (22 entries).</summary>
        public readonly void CopyLocalRotations(Span<Quat> dst22)
        {
            for (int j = 0; j < Skeleton.JointCount; j++) dst22[j] = Local(j);
        }

        public readonly void CopyPositions(Span<Vec3> dst22)
        {
            for (int j = 0; j < Skeleton.JointCount; j++) dst22[j] = Position(j);
        }

        public readonly void CopyGlobalRotations(Span<Quat> dst22)
        {
            for (int j = 0; j < Skeleton.JointCount; j++) dst22[j] = GlobalRotation(j);
        }

        /// <summary>The rest pose of a body standing with its pelvis at <paramref name="rootPosition"/>, facing +Z.</summary>
        public static BodyPose Rest(in BodyShape shape, Vec3 rootPosition)
        {
            var pose = new BodyPose();
            Span<Quat> local = stackalloc Quat[Skeleton.JointCount];
            for (int j = 0; j < Skeleton.JointCount; j++) local[j] = Quat.Identity;
            pose.SetFromLocal(shape, rootPosition, local);
            return pose;
        }

        /// <summary>Sets local rotations, root, and the FK positions and rotations that follow from them.</summary>
        public void SetFromLocal(in BodyShape shape, Vec3 root, ReadOnlySpan<Quat> local22)
        {
            Span<Vec3> pos = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> glob = stackalloc Quat[Skeleton.JointCount];
            ForwardKinematics.Compute(shape, root, Quat.Identity, local22, pos, glob);
            rootPosition = root;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                SetLocal(j, local22[j]);
                SetPosition(j, pos[j]);
                SetGlobalRotation(j, glob[j]);
            }
        }
    }
}
