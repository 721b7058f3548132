using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The inverse of <see cref="PoseDecoder"/>: a ground-truth pose to the 125-float sample x (model.md, "Sample
    /// layout"), as the trainer's <c>sample.encode</c> builds training targets. Used by tests and tools.
    /// </summary>
    internal static class SampleEncoder
    {
        /// <summary>
        /// Encodes one frame. <paramref name="local22"/>: local rotations with entry 0 the pelvis's world rotation;
        /// <paramref name="rootPosition"/>: the pelvis's world position; controller poses in the world (their
        /// <see cref="DevicePose.isTracked"/> is ignored: the wrist-in-controller block is always computed from the
        /// given pose; a non-unit rotation is normalised, identity if degenerate); <paramref name="contacts4"/>: the
        /// contact labels (L_ankle, R_ankle, L_foot, R_foot). Twist angles are taken about each joint's main-child rest
        /// offset.
        /// </summary>
        public static void Encode(ReadOnlySpan<Quat> local22, Vec3 rootPosition, in BodyShape shape,
            in CanonicalFrame frame, in DevicePose left, in DevicePose right, ReadOnlySpan<float> contacts4, Span<float> x125)
        {
            Span<Vec3> pos = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> glob = stackalloc Quat[Skeleton.JointCount];
            ForwardKinematics.Compute(shape, rootPosition, Quat.Identity, local22, pos, glob);
            Quat inv = Quat.Inverse(Quat.NormalizeSafe(frame.rotation));

            for (int i = 0; i < SampleLayout.ContactCount; i++) x125[SampleLayout.Contacts + i] = contacts4[i];
            Write3(x125, SampleLayout.PelvisPosition, inv * (pos[0] - frame.origin));

            for (int i = 0; i < SampleLayout.TorsoRotationCount; i++)
            {
                int j = SampleLayout.TorsoJoint(i);
                Quat q = j == 0 ? inv * glob[0] : local22[j];
                Rotation.ToRot6D(q, x125.Slice(SampleLayout.TorsoRotation(i), 6));
            }
            for (int i = 0; i < SampleLayout.EndRotationCount; i++)
                Rotation.ToRot6D(local22[SampleLayout.EndJoint(i)], x125.Slice(SampleLayout.EndRotation(i), 6));

            for (int i = 0; i < SampleLayout.RelativePositionCount; i++)
                Write3(x125, SampleLayout.RelativePosition(i), inv * (pos[SampleLayout.RelativeJoint(i)] - pos[0]));

            Quat lr = Quat.Inverse(Quat.NormalizeSafe(left.rotation));
            Quat rr = Quat.Inverse(Quat.NormalizeSafe(right.rotation));
            Write3(x125, SampleLayout.WristInControllerOf(0), lr * (pos[(int)Joint.LeftWrist] - left.position));
            Write3(x125, SampleLayout.WristInControllerOf(1), rr * (pos[(int)Joint.RightWrist] - right.position));

            for (int i = 0; i < SampleLayout.TwistCount; i++)
            {
                int j = SampleLayout.TwistJoint(i);
                float theta = SwingTwist.TwistAngle(local22[j], shape[Skeleton.MainChild(j)]);
                x125[SampleLayout.Twist(i)] = MathF.Cos(theta);
                x125[SampleLayout.Twist(i) + 1] = MathF.Sin(theta);
            }
        }

        static void Write3(Span<float> x, int start, Vec3 v)
        {
            x[start] = v.x; x[start + 1] = v.y; x[start + 2] = v.z;
        }
    }
}
