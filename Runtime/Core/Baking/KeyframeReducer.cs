using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// Drops keys from a curve sampled once per frame while the curve rebuilt from the kept keys stays within a
    /// stated error at every original frame: Douglas-Peucker on the interpolation the animation system uses
    /// (linear for numbers and positions, slerp or nlerp for rotations). A span is kept as one segment when the
    /// interpolation between its end keys is within the bound at every frame inside it; otherwise it is split at
    /// its worst frame and both halves are tried again. The first and last frames are always kept, so a straight
    /// line (or a constant) reduces to two keys (one for a single frame). Non-finite values are kept as keys and
    /// never interpolated across (their neighbours keep them).
    /// Returns the kept frame indices, ascending.
    /// </summary>
    public static class KeyframeReducer
    {
        /// <summary>A number curve; <paramref name="maxError"/> in the curve's unit (0 keeps every key that is not exactly on the line).</summary>
        public static int[] Reduce(ReadOnlySpan<float> values, float maxError)
        {
            CheckBound(maxError);
            var keep = new bool[values.Length];
            if (!Trivial(values.Length, keep))
            {
                float[] v = values.ToArray();
                Run(v.Length, keep, (a, b, i) =>
                {
                    if (!float.IsFinite(v[a]) || !float.IsFinite(v[b]) || !float.IsFinite(v[i])) return float.PositiveInfinity;
                    float t = (float)(i - a) / (b - a);
                    return Math.Abs(v[a] + (v[b] - v[a]) * t - v[i]);
                }, maxError);
            }
            return Indices(keep);
        }

        /// <summary>A position curve (x, y, z sharing keys); <paramref name="maxError"/> is the distance bound (m).</summary>
        public static int[] Reduce(ReadOnlySpan<Vec3> values, float maxError)
        {
            CheckBound(maxError);
            var keep = new bool[values.Length];
            if (!Trivial(values.Length, keep))
            {
                Vec3[] v = values.ToArray();
                Run(v.Length, keep, (a, b, i) =>
                {
                    if (!v[a].IsFinite || !v[b].IsFinite || !v[i].IsFinite) return float.PositiveInfinity;
                    float t = (float)(i - a) / (b - a);
                    return Vec3.Distance(Vec3.Lerp(v[a], v[b], t), v[i]);
                }, maxError);
            }
            return Indices(keep);
        }

        /// <summary>A rotation curve; <paramref name="maxErrorDegrees"/> bounds the angle between the rebuilt and the original rotation.</summary>
        public static int[] Reduce(ReadOnlySpan<Quat> values, float maxErrorDegrees, RotationInterpolation interpolation = RotationInterpolation.Slerp)
        {
            CheckBound(maxErrorDegrees);
            var keep = new bool[values.Length];
            if (!Trivial(values.Length, keep))
            {
                Quat[] v = values.ToArray();
                Run(v.Length, keep, (a, b, i) =>
                {
                    if (!v[a].IsFinite || !v[b].IsFinite || !v[i].IsFinite) return float.PositiveInfinity;
                    float t = (float)(i - a) / (b - a);
                    return AngleDegrees(Interpolate(v[a], v[b], t, interpolation), v[i]);
                }, maxErrorDegrees);
            }
            return Indices(keep);
        }

        /// <summary>The rotation between two keys as the reduction assumes the animation system rebuilds it.</summary>
        public static Quat Interpolate(Quat a, Quat b, float t, RotationInterpolation interpolation)
        {
            if (interpolation == RotationInterpolation.Slerp) return Quat.Slerp(a, b, t);
            if (Quat.Dot(a, b) < 0f) b = -b;
            return Quat.NormalizeSafe(new Quat(a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, a.w + (b.w - a.w) * t));
        }

        /// <summary>
        /// The angle between two rotations in degrees (q and -q are the same rotation), from the relative rotation's
        /// vector and scalar parts in double (an acos of the dot product loses a few hundredths of a degree near 0).
        /// </summary>
        public static float AngleDegrees(Quat a, Quat b)
        {
            double la = Math.Sqrt(a.LengthSquared), lb = Math.Sqrt(b.LengthSquared);
            if (!(la > 0) || !(lb > 0)) return float.PositiveInfinity;
            double ax = a.x / la, ay = a.y / la, az = a.z / la, aw = a.w / la;
            double bx = b.x / lb, by = b.y / lb, bz = b.z / lb, bw = b.w / lb;
            // conj(a) * b
            double w = aw * bw + ax * bx + ay * by + az * bz;
            double x = aw * bx - bw * ax - (ay * bz - az * by);
            double y = aw * by - bw * ay - (az * bx - ax * bz);
            double z = aw * bz - bw * az - (ax * by - ay * bx);
            double v = Math.Sqrt(x * x + y * y + z * z);
            return (float)(2.0 * Math.Atan2(v, Math.Abs(w)) * (180.0 / Math.PI));
        }

        static void CheckBound(float maxError)
        {
            if (!(maxError >= 0f) || float.IsInfinity(maxError))
                throw new ArgumentOutOfRangeException(nameof(maxError), maxError, "the error bound is a finite number, 0 or more");
        }

        static bool Trivial(int n, bool[] keep)
        {
            if (n > 2) return false;
            for (int i = 0; i < n; i++) keep[i] = true;
            return true;
        }

        /// <summary>Douglas-Peucker with an explicit stack (a long clip would overflow a recursion).</summary>
        static void Run(int n, bool[] keep, Func<int, int, int, float> error, float bound)
        {
            keep[0] = keep[n - 1] = true;
            var stack = new Stack<(int, int)>();
            stack.Push((0, n - 1));
            while (stack.Count > 0)
            {
                (int a, int b) = stack.Pop();
                if (b - a < 2) continue;
                int worst = -1;
                float worstError = -1f;
                for (int i = a + 1; i < b; i++)
                {
                    float e = error(a, b, i);
                    if (!(e <= worstError)) { worst = i; worstError = e; }
                    if (float.IsPositiveInfinity(e) || float.IsNaN(e)) break;
                }
                if (worstError <= bound) continue;
                keep[worst] = true;
                stack.Push((a, worst));
                stack.Push((worst, b));
            }
        }

        static int[] Indices(bool[] keep)
        {
            int n = 0;
            foreach (bool k in keep) if (k) n++;
            var result = new int[n];
            for (int i = 0, k = 0; i < keep.Length; i++) if (keep[i]) result[k++] = i;
            return result;
        }
    }
}
