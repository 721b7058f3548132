using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Forward kinematics of body-model.md: <c>G_j = G_parent * q_j</c>, <c>P_j = P_parent + G_parent * o_j</c>.
    /// One pass in joint order (parents precede children); allocation-free.
    /// </summary>
    internal static class ForwardKinematics
    {
        /// <summary>
        /// Global positions and rotations of all 22 joints. <c>G_0 = rootRotation * local[0]</c> and
        /// <c>P_0 = rootPosition</c>: pass the pelvis's world rotation either as <paramref name="rootRotation"/>
        /// with <c>local[0]</c> identity, or as <c>local[0]</c> with identity root (as <see cref="BodyPose"/> does).
        /// Spans need 22 elements.
        /// </summary>
        public static void Compute(in BodyShape shape, Vec3 rootPosition, Quat rootRotation, ReadOnlySpan<Quat> local,
            Span<Vec3> globalPositions, Span<Quat> globalRotations)
        {
            globalPositions[0] = rootPosition;
            globalRotations[0] = rootRotation * local[0];
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                int p = Skeleton.Parent(j);
                Quat gp = globalRotations[p];
                globalPositions[j] = globalPositions[p] + gp * shape[j];
                globalRotations[j] = gp * local[j];
            }
        }
    }
}
