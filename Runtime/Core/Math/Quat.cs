using System;
using System.Runtime.CompilerServices;

namespace EgoMDM.Core
{
    /// <summary>
    /// A rotation quaternion with the memory layout of UnityEngine.Quaternion and Unity.Mathematics.quaternion
    /// (x, y, z, w). Hamilton algebra: <c>a * b</c> applies b first, then a, as in Unity.
    /// </summary>
    [Serializable]
    public struct Quat : IEquatable<Quat>
    {
        public float x, y, z, w;

        public static readonly Quat Identity = new Quat(0f, 0f, 0f, 1f);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public Quat(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat operator *(Quat a, Quat b) => new Quat(
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);

        /// <summary>Rotates a vector: q * v * conj(q).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator *(Quat q, Vec3 v)
        {
            // t = 2 * cross(q.xyz, v); v' = v + w * t + cross(q.xyz, t)
            float tx = 2f * (q.y * v.z - q.z * v.y);
            float ty = 2f * (q.z * v.x - q.x * v.z);
            float tz = 2f * (q.x * v.y - q.y * v.x);
            return new Vec3(
                v.x + q.w * tx + (q.y * tz - q.z * ty),
                v.y + q.w * ty + (q.z * tx - q.x * tz),
                v.z + q.w * tz + (q.x * ty - q.y * tx));
        }

        public Quat Conjugate => new Quat(-x, -y, -z, w);

        /// <summary>Inverse of a unit quaternion (its conjugate).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat Inverse(Quat q) => new Quat(-q.x, -q.y, -q.z, q.w);

        public static float Dot(Quat a, Quat b) => a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;

        public float LengthSquared => x * x + y * y + z * z + w * w;

        /// <summary>Unit quaternion, or identity for a zero or non-finite input (documented fallback).</summary>
        public static Quat NormalizeSafe(Quat q)
        {
            float n2 = q.LengthSquared;
            if (!(n2 > 1e-20f) || !float.IsFinite(n2)) return Identity;
            float inv = 1f / MathF.Sqrt(n2);
            return new Quat(q.x * inv, q.y * inv, q.z * inv, q.w * inv);
        }

        /// <summary>Rotation of <paramref name="angle"/> radians about a unit axis.</summary>
        public static Quat AxisAngle(Vec3 unitAxis, float angle)
        {
            float s = MathF.Sin(0.5f * angle), c = MathF.Cos(0.5f * angle);
            return new Quat(unitAxis.x * s, unitAxis.y * s, unitAxis.z * s, c);
        }

        /// <summary>
        /// Rotation by <paramref name="yaw"/> radians about +Y: turns +Z (forward) towards +X (right) for a positive
        /// yaw, so <c>YawRotation(yaw) * (0,0,1) = (sin yaw, 0, cos yaw)</c> (signals.md).
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat YawRotation(float yaw) => new Quat(0f, MathF.Sin(0.5f * yaw), 0f, MathF.Cos(0.5f * yaw));

        /// <summary>
        /// Spherical interpolation along the shortest arc (b is negated when <c>dot(a, b) &lt; 0</c>); t is not
        /// clamped. Nearly equal inputs use a normalised lerp, where slerp's sin(angle) division loses precision.
        /// Non-unit inputs are normalised first (identity fallback).
        /// </summary>
        public static Quat Slerp(Quat a, Quat b, float t)
        {
            a = NormalizeSafe(a); b = NormalizeSafe(b);
            float d = Dot(a, b);
            if (d < 0f) { d = -d; b = new Quat(-b.x, -b.y, -b.z, -b.w); }
            float wa, wb;
            if (d > 0.9995f)
            {
                wa = 1f - t; wb = t;
            }
            else
            {
                float theta = MathF.Acos(d);
                float invSin = 1f / MathF.Sin(theta);
                wa = MathF.Sin((1f - t) * theta) * invSin;
                wb = MathF.Sin(t * theta) * invSin;
            }
            return NormalizeSafe(new Quat(wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z, wa * a.w + wb * b.w));
        }

        /// <summary>Rotation angle in [0, pi] between two unit quaternions (sign-invariant).</summary>
        public static float Angle(Quat a, Quat b)
        {
            float d = MathF.Abs(Dot(NormalizeSafe(a), NormalizeSafe(b)));
            return 2f * MathF.Acos(MathF.Min(d, 1f));
        }

        public static Quat operator -(Quat q) => new Quat(-q.x, -q.y, -q.z, -q.w);

        public bool IsFinite => float.IsFinite(x) && float.IsFinite(y) && float.IsFinite(z) && float.IsFinite(w);

        public bool Equals(Quat o) => x == o.x && y == o.y && z == o.z && w == o.w;
        public override bool Equals(object obj) => obj is Quat o && Equals(o);
        public override int GetHashCode() => HashCode.Combine(x, y, z, w);
        public override string ToString() => $"({x:F5}, {y:F5}, {z:F5}, {w:F5})";
    }
}
