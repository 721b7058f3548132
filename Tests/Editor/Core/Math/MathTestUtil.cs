using System;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>Random rotations and tolerant comparisons shared by the math, IK and decoding tests.</summary>
    static class MathTestUtil
    {
        public static Vec3 RandomUnit(Random rng)
        {
            while (true)
            {
                var v = new Vec3((float)(rng.NextDouble() * 2 - 1), (float)(rng.NextDouble() * 2 - 1), (float)(rng.NextDouble() * 2 - 1));
                float l = v.Length;
                if (l > 0.1f && l <= 1f) return v / l;
            }
        }

        /// <summary>Uniform random rotation (normalised 4D Gaussian).</summary>
        public static Quat RandomQuat(Random rng)
        {
            double g() => Math.Sqrt(-2 * Math.Log(1 - rng.NextDouble())) * Math.Cos(2 * Math.PI * rng.NextDouble());
            return Quat.NormalizeSafe(new Quat((float)g(), (float)g(), (float)g(), (float)g()));
        }

        public static Quat RandomQuatWithin(Random rng, float maxAngle) =>
            Rotation.FromAxisAngle(RandomUnit(rng), (float)(rng.NextDouble() * maxAngle));

        /// <summary>Largest component difference up to the quaternion sign.</summary>
        public static float QuatDistance(Quat a, Quat b)
        {
            float d1 = Math.Max(Math.Max(Math.Abs(a.x - b.x), Math.Abs(a.y - b.y)), Math.Max(Math.Abs(a.z - b.z), Math.Abs(a.w - b.w)));
            float d2 = Math.Max(Math.Max(Math.Abs(a.x + b.x), Math.Abs(a.y + b.y)), Math.Max(Math.Abs(a.z + b.z), Math.Abs(a.w + b.w)));
            return Math.Min(d1, d2);
        }

        public static float MatDistance(Mat3 a, Mat3 b) => Math.Max(Vec3.Distance(a.Column0, b.Column0),
            Math.Max(Vec3.Distance(a.Column1, b.Column1), Vec3.Distance(a.Column2, b.Column2)));
    }
}
