using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class KeyframeReducerTests
    {
        // The tests rebuild curves themselves (linear between kept keys, slerp in double precision), independently of
        // the reducer's own interpolation.
        static double RebuiltError(float[] v, int[] keys, int frame)
        {
            int k = Array.BinarySearch(keys, frame);
            if (k >= 0) return 0;
            int b = ~k, a = b - 1;
            double t = (double)(frame - keys[a]) / (keys[b] - keys[a]);
            return Math.Abs(v[keys[a]] + (v[keys[b]] - v[keys[a]]) * t - v[frame]);
        }

        static double[] SlerpD(Quat a, Quat b, double t)
        {
            double[] p = { a.x, a.y, a.z, a.w }, q = { b.x, b.y, b.z, b.w };
            double dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
            if (dot < 0) { for (int i = 0; i < 4; i++) q[i] = -q[i]; dot = -dot; }
            double theta = Math.Acos(Math.Min(1.0, dot));
            var r = new double[4];
            if (theta < 1e-9) { Array.Copy(p, r, 4); return r; }
            double s = Math.Sin(theta), wa = Math.Sin((1 - t) * theta) / s, wb = Math.Sin(t * theta) / s;
            for (int i = 0; i < 4; i++) r[i] = wa * p[i] + wb * q[i];
            return r;
        }

        static double AngleDeg(double[] r, Quat q)
        {
            double n = Math.Sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
            double d = Math.Abs((r[0] * q.x + r[1] * q.y + r[2] * q.z + r[3] * q.w) / n);
            return 2 * Math.Acos(Math.Min(1.0, d)) * 180 / Math.PI;
        }

        static void AssertKeysValid(int[] keys, int n)
        {
            Assert.AreEqual(0, keys[0]);
            Assert.AreEqual(n - 1, keys[keys.Length - 1]);
            for (int i = 1; i < keys.Length; i++) Assert.Less(keys[i - 1], keys[i]);
        }

        [Test]
        public void AReducedNumberCurveStaysWithinItsBoundAtEveryFrame([Values(0.001f, 0.01f, 0.1f)] float bound)
        {
            var rng = new Random(3);
            var v = new float[600];
            float x = 0, vel = 0;
            for (int f = 0; f < v.Length; f++) { vel += (float)(rng.NextDouble() - 0.5) * 0.01f; x += vel; v[f] = x; }
            int[] keys = KeyframeReducer.Reduce(v, bound);
            AssertKeysValid(keys, v.Length);
            for (int f = 0; f < v.Length; f++) Assert.LessOrEqual(RebuiltError(v, keys, f), bound * 1.0001 + 1e-6, "frame " + f);
            Assert.Less(keys.Length, bound >= 0.01f ? v.Length / 4 : v.Length, "a smooth curve loses keys, most of them under a loose bound");
        }

        [Test]
        public void AStraightLineAndAConstantReduceToTwoKeys()
        {
            var line = new float[500];
            for (int f = 0; f < line.Length; f++) line[f] = 0.25f + 0.5f * f;
            CollectionAssert.AreEqual(new[] { 0, 499 }, KeyframeReducer.Reduce(line, 1e-3f));
            var points = new Vec3[300];
            for (int f = 0; f < points.Length; f++) points[f] = new Vec3(1f, 2f, 3f) + new Vec3(0.01f, -0.02f, 0.005f) * f;
            CollectionAssert.AreEqual(new[] { 0, 299 }, KeyframeReducer.Reduce(points, 1e-4f));
            var still = new Quat[200];
            for (int f = 0; f < still.Length; f++) still[f] = Quat.YawRotation(0.7f);
            CollectionAssert.AreEqual(new[] { 0, 199 }, KeyframeReducer.Reduce(still, 0.01f));
            CollectionAssert.AreEqual(new[] { 0 }, KeyframeReducer.Reduce(new[] { 4f }, 0.1f));
            CollectionAssert.IsEmpty(KeyframeReducer.Reduce(ReadOnlySpan<float>.Empty, 0.1f));
        }

        [Test]
        public void AConstantSpeedTurnReducesToTwoKeysWithSlerp()
        {
            var turn = new Quat[240];
            for (int f = 0; f < turn.Length; f++) turn[f] = Quat.AxisAngle(Vec3.NormalizeOr(new Vec3(0.3f, 1f, 0.2f), new Vec3(0, 1, 0)), 0.01f * f);
            CollectionAssert.AreEqual(new[] { 0, 239 }, KeyframeReducer.Reduce(turn, 0.05f, RotationInterpolation.Slerp));
            // Nlerp does not keep a constant speed over a 137 degree arc: it needs keys in between.
            Assert.Greater(KeyframeReducer.Reduce(turn, 0.05f, RotationInterpolation.Nlerp).Length, 2);
        }

        [Test]
        public void NoiseAboveTheBoundKeepsEveryKey()
        {
            var v = new float[101];
            for (int f = 0; f < v.Length; f++) v[f] = f % 2 == 0 ? 0.05f : -0.05f;
            Assert.AreEqual(v.Length, KeyframeReducer.Reduce(v, 0.04f).Length, "every frame is 0.1 from the line through its neighbours");
            Assert.AreEqual(2, KeyframeReducer.Reduce(v, 0.11f).Length, "under a larger bound the noise is a constant");
        }

        [Test]
        public void AReducedRotationCurveStaysWithinItsBoundAtEveryFrame([Values(0.1f, 1f, 5f)] float degrees)
        {
            var rng = new Random(8);
            var q = new Quat[400];
            Vec3 axis = new Vec3(0, 1, 0);
            float angle = 0;
            for (int f = 0; f < q.Length; f++)
            {
                axis = Vec3.NormalizeOr(axis + new Vec3((float)rng.NextDouble() - 0.5f, (float)rng.NextDouble() - 0.5f, (float)rng.NextDouble() - 0.5f) * 0.05f, new Vec3(0, 1, 0));
                angle += 0.02f;
                q[f] = Quat.AxisAngle(axis, angle);
                if (f % 3 == 0) q[f] = -q[f]; // the same rotation: the reducer must not see a jump
            }
            int[] keys = KeyframeReducer.Reduce(q, degrees);
            AssertKeysValid(keys, q.Length);
            for (int f = 0; f < q.Length; f++)
            {
                int k = Array.BinarySearch(keys, f);
                if (k >= 0) continue;
                int b = ~k, a = b - 1;
                double t = (double)(f - keys[a]) / (keys[b] - keys[a]);
                Assert.LessOrEqual(AngleDeg(SlerpD(q[keys[a]], q[keys[b]], t), q[f]), degrees + 0.05, "frame " + f);
            }
            Assert.Less(keys.Length, q.Length, "some keys go");
        }

        [Test]
        public void NonFiniteValuesAreKeptAndNeverInterpolatedAcross()
        {
            var v = new float[50];
            for (int f = 0; f < v.Length; f++) v[f] = f;
            v[25] = float.NaN;
            int[] keys = KeyframeReducer.Reduce(v, 0.01f);
            CollectionAssert.Contains(keys, 25);
            CollectionAssert.Contains(keys, 24);
            CollectionAssert.Contains(keys, 26);
        }

        [Test]
        public void TheAngleBetweenRotationsIsTheTurnBetweenThem([Values(0.0, 0.001, 0.5, 45.0, 179.0)] double degrees)
        {
            Vec3 axis = Vec3.NormalizeOr(new Vec3(0.2f, -0.5f, 0.8f), new Vec3(0, 1, 0));
            Quat a = Quat.AxisAngle(new Vec3(1, 0, 0), 0.4f);
            Quat b = Quat.AxisAngle(axis, (float)(degrees * Math.PI / 180)) * a;
            Assert.AreEqual(degrees, KeyframeReducer.AngleDegrees(a, b), 1e-3 + degrees * 1e-5);
            Assert.AreEqual(degrees, KeyframeReducer.AngleDegrees(a, -b), 1e-3 + degrees * 1e-5, "q and -q are one rotation");
        }

        [Test]
        public void ABadBoundIsRefused()
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => KeyframeReducer.Reduce(new float[3], -1f));
            Assert.Throws<ArgumentOutOfRangeException>(() => KeyframeReducer.Reduce(new Vec3[3], float.NaN));
            Assert.Throws<ArgumentOutOfRangeException>(() => KeyframeReducer.Reduce(new Quat[3], float.PositiveInfinity));
        }
    }
}
