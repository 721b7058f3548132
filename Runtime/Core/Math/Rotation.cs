using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Conversions between rotation representations (quaternion, rot6d, axis-angle, rotation vector) and the
    /// constructions the contract names (minimal-arc rotation, <c>Frame(a, h)</c>). Static and allocation-free.
    /// </summary>
    internal static class Rotation
    {
        /// <summary>Below this length a rot6d column or a direction counts as degenerate.</summary>
        public const float DegenerateLength = 1e-6f;

        /// <summary>
        /// Writes the first two columns of q's matrix, column 0 then column 1:
        /// <c>[m00, m10, m20, m01, m11, m21]</c> (signals.md). <paramref name="dst6"/> needs 6 floats.
        /// </summary>
        public static void ToRot6D(Quat q, Span<float> dst6)
        {
            Mat3 m = Mat3.FromQuat(Quat.NormalizeSafe(q));
            dst6[0] = m.m00; dst6[1] = m.m10; dst6[2] = m.m20;
            dst6[3] = m.m01; dst6[4] = m.m11; dst6[5] = m.m21;
        }

        /// <summary>
        /// Gram-Schmidt of the two columns (model.md, <c>R6</c>): <c>a1 = c0/|c0|</c>,
        /// <c>a2 = normalize(c1 - (a1.c1) a1)</c>, <c>a3 = a1 x a2</c>. Fallback: identity matrix when
        /// |c0| or the orthogonalised |c1| is below <see cref="DegenerateLength"/> or any value is not finite.
        /// </summary>
        public static Mat3 MatrixFromRot6D(ReadOnlySpan<float> src6)
        {
            var c0 = new Vec3(src6[0], src6[1], src6[2]);
            var c1 = new Vec3(src6[3], src6[4], src6[5]);
            if (!c0.IsFinite || !c1.IsFinite) return Mat3.Identity;
            float l0 = c0.Length;
            if (!(l0 >= DegenerateLength)) return Mat3.Identity;
            Vec3 a1 = c0 / l0;
            Vec3 p = c1 - a1 * Vec3.Dot(a1, c1);
            float l1 = p.Length;
            if (!(l1 >= DegenerateLength)) return Mat3.Identity;
            Vec3 a2 = p / l1;
            return new Mat3(a1, a2, Vec3.Cross(a1, a2));
        }

        /// <summary>Quaternion of <see cref="MatrixFromRot6D"/> (identity fallback for degenerate input).</summary>
        public static Quat FromRot6D(ReadOnlySpan<float> src6) => Mat3.ToQuat(MatrixFromRot6D(src6));

        /// <summary>Rotation of <paramref name="angle"/> radians about <paramref name="axis"/> (normalised here;
        /// a zero or non-finite axis gives identity).</summary>
        public static Quat FromAxisAngle(Vec3 axis, float angle)
        {
            float len = axis.Length;
            if (!(len > 1e-12f) || !float.IsFinite(len) || !float.IsFinite(angle)) return Quat.Identity;
            return Quat.AxisAngle(axis / len, angle);
        }

        /// <summary>
        /// Unit axis and angle in [0, pi] of q (q and -q give the same result). For a rotation closer to identity
        /// than float precision resolves, the axis is +X and the angle 0.
        /// </summary>
        public static void ToAxisAngle(Quat q, out Vec3 axis, out float angle)
        {
            q = Quat.NormalizeSafe(q);
            if (q.w < 0f) q = -q;
            var v = new Vec3(q.x, q.y, q.z);
            float s = v.Length;
            if (!(s > 1e-12f)) { axis = Vec3.UnitX; angle = 0f; return; }
            axis = v / s;
            angle = 2f * MathF.Atan2(s, q.w);
        }

        /// <summary>Rotation vector (axis * angle, angle in [0, pi]): the logarithm map of a unit quaternion.</summary>
        public static Vec3 ToRotationVector(Quat q)
        {
            ToAxisAngle(q, out Vec3 axis, out float angle);
            return axis * angle;
        }

        /// <summary>Exponential map: rotation of |r| radians about r. Small vectors use the first-order series
        /// so the result is continuous at zero.</summary>
        public static Quat FromRotationVector(Vec3 r)
        {
            if (!r.IsFinite) return Quat.Identity;
            float angle = r.Length;
            if (angle < 1e-6f) return Quat.NormalizeSafe(new Quat(0.5f * r.x, 0.5f * r.y, 0.5f * r.z, 1f));
            return Quat.AxisAngle(r / angle, angle);
        }

        /// <summary>
        /// A unit vector perpendicular to <paramref name="v"/> (not necessarily unit): the normalised cross product of
        /// v with the basis axis of v's smallest absolute component (ties: X before Y before Z). Zero v gives +X.
        /// Deterministic, so the trainer can mirror it.
        /// </summary>
        public static Vec3 AnyPerpendicular(Vec3 v)
        {
            float ax = MathF.Abs(v.x), ay = MathF.Abs(v.y), az = MathF.Abs(v.z);
            Vec3 e = ax <= ay && ax <= az ? Vec3.UnitX : ay <= az ? Vec3.UnitY : Vec3.UnitZ;
            return Vec3.NormalizeOr(Vec3.Cross(v, e), Vec3.UnitX);
        }

        /// <summary>
        /// Minimal-arc rotation taking the direction of <paramref name="from"/> onto that of <paramref name="to"/>
        /// (about <c>from x to</c>). Fallbacks: identity if either vector is shorter than
        /// <see cref="DegenerateLength"/> or not finite; for antiparallel directions (<c>dot &lt; -1 + 1e-6</c>)
        /// pi about <see cref="AnyPerpendicular"/>(from).
        /// </summary>
        public static Quat FromToRotation(Vec3 from, Vec3 to)
        {
            if (!from.IsFinite || !to.IsFinite) return Quat.Identity;
            float lf = from.Length, lt = to.Length;
            if (!(lf >= DegenerateLength) || !(lt >= DegenerateLength)) return Quat.Identity;
            Vec3 a = from / lf, b = to / lt;
            float d = Vec3.Dot(a, b);
            if (d < -1f + 1e-6f)
            {
                Vec3 axis = AnyPerpendicular(a);
                return new Quat(axis.x, axis.y, axis.z, 0f);
            }
            Vec3 c = Vec3.Cross(a, b);
            // (cross, 1 + dot) is the quaternion of twice the angle's half-vector; normalising avoids trigonometry.
            return Quat.NormalizeSafe(new Quat(c.x, c.y, c.z, 1f + d));
        }

        /// <summary>
        /// <c>Frame(a, h)</c> of body-model.md: the rotation matrix with columns <c>e_a = a/|a|</c>,
        /// <c>e_h = normalize(h - (h.e_a) e_a)</c>, <c>e_a x e_h</c>. Fallbacks: a degenerate a gives identity;
        /// an h parallel to a (orthogonalised part shorter than <see cref="DegenerateLength"/>) uses
        /// <see cref="AnyPerpendicular"/>(e_a) as e_h.
        /// </summary>
        public static Mat3 Frame(Vec3 a, Vec3 h)
        {
            if (!a.IsFinite) return Mat3.Identity;
            float la = a.Length;
            if (!(la >= DegenerateLength)) return Mat3.Identity;
            Vec3 ea = a / la;
            Vec3 p = h.IsFinite ? h - ea * Vec3.Dot(h, ea) : Vec3.Zero;
            float lp = p.Length;
            Vec3 eh = lp >= DegenerateLength ? p / lp : AnyPerpendicular(ea);
            return new Mat3(ea, eh, Vec3.Cross(ea, eh));
        }

        /// <summary>Quaternion of <see cref="Frame(Vec3, Vec3)"/>.</summary>
        public static Quat FrameRotation(Vec3 a, Vec3 h) => Mat3.ToQuat(Frame(a, h));
    }
}
