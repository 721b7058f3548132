using System;
using System.Runtime.CompilerServices;

namespace EgoMDM.Core
{
    /// <summary>
    /// A 3×3 matrix stored column-major (m00, m10, m20 = column 0, then column 1, then column 2), so that the
    /// first six floats are the rot6d of signals.md. <c>mRC</c> is row R, column C; <c>M * v</c> multiplies a
    /// column vector. For a rotation, column k is the image of the k-th basis axis.
    /// </summary>
    [Serializable]
    internal struct Mat3 : IEquatable<Mat3>
    {
        public float m00, m10, m20;
        public float m01, m11, m21;
        public float m02, m12, m22;

        public static readonly Mat3 Identity = new Mat3(Vec3.UnitX, Vec3.UnitY, Vec3.UnitZ);

        /// <summary>Builds the matrix from its three columns.</summary>
        public Mat3(Vec3 c0, Vec3 c1, Vec3 c2)
        {
            m00 = c0.x; m10 = c0.y; m20 = c0.z;
            m01 = c1.x; m11 = c1.y; m21 = c1.z;
            m02 = c2.x; m12 = c2.y; m22 = c2.z;
        }

        public Vec3 Column0 => new Vec3(m00, m10, m20);
        public Vec3 Column1 => new Vec3(m01, m11, m21);
        public Vec3 Column2 => new Vec3(m02, m12, m22);

        public Vec3 Row0 => new Vec3(m00, m01, m02);
        public Vec3 Row1 => new Vec3(m10, m11, m12);
        public Vec3 Row2 => new Vec3(m20, m21, m22);

        /// <summary>Column <paramref name="k"/> (0..2); any other index gives column 2.</summary>
        public Vec3 Column(int k) => k == 0 ? Column0 : k == 1 ? Column1 : Column2;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 operator *(Mat3 m, Vec3 v) => new Vec3(
            m.m00 * v.x + m.m01 * v.y + m.m02 * v.z,
            m.m10 * v.x + m.m11 * v.y + m.m12 * v.z,
            m.m20 * v.x + m.m21 * v.y + m.m22 * v.z);

        public static Mat3 operator *(Mat3 a, Mat3 b) => new Mat3(a * b.Column0, a * b.Column1, a * b.Column2);

        public static Mat3 Transpose(Mat3 m) => new Mat3(m.Row0, m.Row1, m.Row2);

        public Mat3 Transposed => Transpose(this);

        public float Determinant => Vec3.Dot(Column0, Vec3.Cross(Column1, Column2));

        /// <summary>The rotation matrix of a unit quaternion (same rotation as <c>q * v * conj(q)</c>).</summary>
        public static Mat3 FromQuat(Quat q)
        {
            float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
            float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
            float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
            Mat3 m;
            m.m00 = 1f - 2f * (yy + zz); m.m10 = 2f * (xy + wz); m.m20 = 2f * (xz - wy);
            m.m01 = 2f * (xy - wz); m.m11 = 1f - 2f * (xx + zz); m.m21 = 2f * (yz + wx);
            m.m02 = 2f * (xz + wy); m.m12 = 2f * (yz - wx); m.m22 = 1f - 2f * (xx + yy);
            return m;
        }

        /// <summary>
        /// Unit quaternion of a rotation matrix by Shepperd's method: it divides by the largest of the four
        /// candidates (trace or a diagonal element), which keeps the result accurate for every rotation angle.
        /// The result has <c>w &gt;= 0</c> when w is the pivot. A non-finite matrix gives identity.
        /// </summary>
        public static Quat ToQuat(Mat3 m)
        {
            float trace = m.m00 + m.m11 + m.m22;
            Quat q;
            if (trace >= m.m00 && trace >= m.m11 && trace >= m.m22)
            {
                float s = MathF.Sqrt(MathF.Max(1f + trace, 0f)) * 2f; // s = 4w
                if (!(s > 1e-12f)) return Quat.Identity;
                q = new Quat((m.m21 - m.m12) / s, (m.m02 - m.m20) / s, (m.m10 - m.m01) / s, 0.25f * s);
            }
            else if (m.m00 >= m.m11 && m.m00 >= m.m22)
            {
                float s = MathF.Sqrt(MathF.Max(1f + m.m00 - m.m11 - m.m22, 0f)) * 2f; // s = 4x
                if (!(s > 1e-12f)) return Quat.Identity;
                q = new Quat(0.25f * s, (m.m01 + m.m10) / s, (m.m02 + m.m20) / s, (m.m21 - m.m12) / s);
            }
            else if (m.m11 >= m.m22)
            {
                float s = MathF.Sqrt(MathF.Max(1f + m.m11 - m.m00 - m.m22, 0f)) * 2f; // s = 4y
                if (!(s > 1e-12f)) return Quat.Identity;
                q = new Quat((m.m01 + m.m10) / s, 0.25f * s, (m.m12 + m.m21) / s, (m.m02 - m.m20) / s);
            }
            else
            {
                float s = MathF.Sqrt(MathF.Max(1f + m.m22 - m.m00 - m.m11, 0f)) * 2f; // s = 4z
                if (!(s > 1e-12f)) return Quat.Identity;
                q = new Quat((m.m02 + m.m20) / s, (m.m12 + m.m21) / s, 0.25f * s, (m.m10 - m.m01) / s);
            }
            return Quat.NormalizeSafe(q);
        }

        /// <summary>
        /// Rodrigues' formula <c>R = I + sin(a) K + (1 - cos(a)) K²</c>, K the cross-product matrix of the unit
        /// axis. Computed on matrices, independently of the quaternion code, so each can check the other.
        /// The axis is normalised here; a zero or non-finite axis gives identity.
        /// </summary>
        public static Mat3 Rodrigues(Vec3 axis, float angle)
        {
            float len = axis.Length;
            if (!(len > 1e-12f) || !float.IsFinite(len) || !float.IsFinite(angle)) return Identity;
            float kx = axis.x / len, ky = axis.y / len, kz = axis.z / len;
            float s = MathF.Sin(angle), c1 = 1f - MathF.Cos(angle);
            Mat3 m;
            // K = [[0,-kz,ky],[kz,0,-kx],[-ky,kx,0]]; K² = k kᵀ - I.
            m.m00 = 1f + c1 * (kx * kx - 1f); m.m01 = -s * kz + c1 * kx * ky; m.m02 = s * ky + c1 * kx * kz;
            m.m10 = s * kz + c1 * kx * ky; m.m11 = 1f + c1 * (ky * ky - 1f); m.m12 = -s * kx + c1 * ky * kz;
            m.m20 = -s * ky + c1 * kx * kz; m.m21 = s * kx + c1 * ky * kz; m.m22 = 1f + c1 * (kz * kz - 1f);
            return m;
        }

        public bool IsFinite => Column0.IsFinite && Column1.IsFinite && Column2.IsFinite;

        public bool Equals(Mat3 o) => Column0.Equals(o.Column0) && Column1.Equals(o.Column1) && Column2.Equals(o.Column2);
        public override bool Equals(object obj) => obj is Mat3 o && Equals(o);
        public override int GetHashCode() => HashCode.Combine(Column0, Column1, Column2);
        public override string ToString() => $"[{Column0} {Column1} {Column2}]";
    }
}
