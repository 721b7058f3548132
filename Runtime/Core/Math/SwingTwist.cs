using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Swing-twist decomposition <c>q = swing * twist</c> about an axis n (model.md): twist is the rotation about n,
    /// swing the remaining rotation about an axis perpendicular to n. Used for the twist (cos, sin) features and the
    /// IK's <c>R_swing * R_twist</c>.
    /// </summary>
    internal static class SwingTwist
    {
        /// <summary>
        /// <c>twist = normalize(w, (v.n) n)</c> (identity when that is zero, i.e. q is a half-turn perpendicular to n),
        /// <c>swing = q * conj(twist)</c>. The axis is normalised here; a degenerate axis gives
        /// swing = q, twist = identity.
        /// </summary>
        public static void Decompose(Quat q, Vec3 axis, out Quat swing, out Quat twist)
        {
            q = Quat.NormalizeSafe(q);
            float len = axis.Length;
            if (!(len > 1e-12f) || !float.IsFinite(len)) { swing = q; twist = Quat.Identity; return; }
            Vec3 n = axis / len;
            float p = q.x * n.x + q.y * n.y + q.z * n.z;
            var t = new Quat(p * n.x, p * n.y, p * n.z, q.w);
            float t2 = t.LengthSquared;
            twist = t2 > 1e-20f ? Quat.NormalizeSafe(t) : Quat.Identity;
            swing = q * twist.Conjugate;
        }

        /// <summary>
        /// Twist angle <c>theta = 2 atan2(v.n, w)</c> of q about the unit-normalised axis, in (-2pi, 2pi]; its cos and
        /// sin do not depend on the sign of q. 0 for a degenerate axis or a half-turn perpendicular to it.
        /// </summary>
        public static float TwistAngle(Quat q, Vec3 axis)
        {
            q = Quat.NormalizeSafe(q);
            float len = axis.Length;
            if (!(len > 1e-12f) || !float.IsFinite(len)) return 0f;
            float p = (q.x * axis.x + q.y * axis.y + q.z * axis.z) / len;
            if (p == 0f && q.w == 0f) return 0f;
            return 2f * MathF.Atan2(p, q.w);
        }

        /// <summary>Inverse of <see cref="Decompose"/>: <c>swing * twist</c>.</summary>
        public static Quat Compose(Quat swing, Quat twist) => swing * twist;

        /// <summary>
        /// <c>swing * R(axis, theta)</c>: the IK's rotation from a swing and a twist angle about the rest axis.
        /// </summary>
        public static Quat Compose(Quat swing, Vec3 axis, float twistAngle) =>
            swing * Rotation.FromAxisAngle(axis, twistAngle);
    }
}
