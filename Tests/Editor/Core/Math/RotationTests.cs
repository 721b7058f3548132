using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class RotationTests
    {
        [Test]
        public void Rot6DIsTheFirstTwoMatrixColumnsAndRoundTrips()
        {
            var rng = new Random(10);
            Span<float> r6 = stackalloc float[6];
            for (int i = 0; i < 1000; i++)
            {
                Quat q = MathTestUtil.RandomQuat(rng);
                Rotation.ToRot6D(q, r6);
                Vec3 c0 = q * Vec3.UnitX, c1 = q * Vec3.UnitY;
                Assert.That(Vec3.Distance(new Vec3(r6[0], r6[1], r6[2]), c0), Is.LessThan(1e-5f));
                Assert.That(Vec3.Distance(new Vec3(r6[3], r6[4], r6[5]), c1), Is.LessThan(1e-5f));
                Assert.That(MathTestUtil.QuatDistance(Rotation.FromRot6D(r6), q), Is.LessThan(2e-6f));
            }
        }

        [Test]
        public void FromRot6DOrthogonalisesByGramSchmidt()
        {
            // c0 along +Z scaled, c1 mixed with c0: a1 = +Z, a2 = +X after removing the Z part, a3 = Z x X = +Y.
            float[] r6 = { 0, 0, 3, 2, 0, 5 };
            Mat3 m = Rotation.MatrixFromRot6D(r6);
            Assert.That(Vec3.Distance(m.Column0, Vec3.UnitZ), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(m.Column1, Vec3.UnitX), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(m.Column2, Vec3.UnitY), Is.LessThan(1e-6f));
        }

        [Test]
        public void DegenerateRot6DFallsBackToIdentity()
        {
            Assert.That(Rotation.FromRot6D(new float[] { 0, 0, 0, 0, 1, 0 }), Is.EqualTo(Quat.Identity));
            Assert.That(Rotation.FromRot6D(new float[] { 1, 0, 0, 2, 0, 0 }), Is.EqualTo(Quat.Identity));
            Assert.That(Rotation.FromRot6D(new float[] { float.NaN, 0, 0, 0, 1, 0 }), Is.EqualTo(Quat.Identity));
            Assert.That(Rotation.FromRot6D(new float[] { float.PositiveInfinity, 0, 0, 0, 1, 0 }), Is.EqualTo(Quat.Identity));
        }

        [Test]
        public void AxisAngleAndRotationVectorRoundTrip()
        {
            var rng = new Random(11);
            for (int i = 0; i < 1000; i++)
            {
                Vec3 axis = MathTestUtil.RandomUnit(rng);
                float angle = (float)(rng.NextDouble() * Math.PI * 0.999);
                Quat q = Rotation.FromAxisAngle(axis, angle);
                Rotation.ToAxisAngle(q, out Vec3 a2, out float ang2);
                Assert.That(ang2, Is.EqualTo(angle).Within(2e-5f));
                if (angle > 1e-3f) Assert.That(Vec3.Distance(a2, axis), Is.LessThan(1e-3f));
                Vec3 rv = Rotation.ToRotationVector(-q); // sign of q must not matter
                Assert.That(MathTestUtil.QuatDistance(Rotation.FromRotationVector(rv), q), Is.LessThan(2e-6f));
            }
            Rotation.ToAxisAngle(Quat.Identity, out Vec3 ia, out float iang);
            Assert.That(iang, Is.EqualTo(0f));
            Assert.That(ia, Is.EqualTo(Vec3.UnitX));
            Assert.That(Rotation.FromRotationVector(new Vec3(1e-8f, 0, 0)).IsFinite, Is.True);
        }

        [Test]
        public void FromToRotationIsTheMinimalArc()
        {
            var rng = new Random(12);
            for (int i = 0; i < 1000; i++)
            {
                Vec3 a = MathTestUtil.RandomUnit(rng) * 0.3f, b = MathTestUtil.RandomUnit(rng) * 2f;
                Quat q = Rotation.FromToRotation(a, b);
                Assert.That(Vec3.Distance(q * (a / a.Length), b / b.Length), Is.LessThan(1e-5f));
                // Minimal: the axis is perpendicular to both, the angle is the angle between them.
                Rotation.ToAxisAngle(q, out Vec3 axis, out float angle);
                float expected = MathF.Acos(Math.Clamp(Vec3.Dot(a, b) / (a.Length * b.Length), -1f, 1f));
                Assert.That(angle, Is.EqualTo(expected).Within(1e-3f));
                Assert.That(Math.Abs(Vec3.Dot(axis, a / a.Length)), Is.LessThan(1e-3f));
            }
        }

        [Test]
        public void FromToRotationHandlesAntiparallelAndDegenerateInput()
        {
            Vec3[] dirs = { Vec3.UnitX, Vec3.UnitY, -Vec3.UnitZ, new Vec3(0.3f, -0.5f, 0.81f) };
            foreach (Vec3 d in dirs)
            {
                Quat q = Rotation.FromToRotation(d, -d);
                Assert.That(q.IsFinite, Is.True);
                Assert.That(Vec3.Distance(q * d, -d), Is.LessThan(1e-5f), d.ToString());
            }
            Assert.That(Rotation.FromToRotation(Vec3.Zero, Vec3.UnitX), Is.EqualTo(Quat.Identity));
            Assert.That(Rotation.FromToRotation(Vec3.UnitX, new Vec3(float.NaN, 0, 0)), Is.EqualTo(Quat.Identity));
            Assert.That(MathTestUtil.QuatDistance(Rotation.FromToRotation(Vec3.UnitY, Vec3.UnitY * 3), Quat.Identity), Is.LessThan(1e-7f));
        }

        [Test]
        public void FrameHasTheContractColumnsAndIsProper()
        {
            // Rest direction -X with hint +Z: columns -X, +Z, (-X) x Z = +Y.
            Mat3 f = Rotation.Frame(-Vec3.UnitX * 0.3f, new Vec3(0.5f, 0, 2f));
            Assert.That(Vec3.Distance(f.Column0, -Vec3.UnitX), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(f.Column1, Vec3.UnitZ), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(f.Column2, Vec3.UnitY), Is.LessThan(1e-6f));
            Assert.That(f.Determinant, Is.EqualTo(1f).Within(1e-6f));
            Mat3 g = Rotation.Frame(Vec3.UnitY, Vec3.UnitY * 2);
            Assert.That(Math.Abs(Vec3.Dot(g.Column0, g.Column1)), Is.LessThan(1e-6f));
            Assert.That(g.Determinant, Is.EqualTo(1f).Within(1e-6f));
            Assert.That(Rotation.Frame(Vec3.Zero, Vec3.UnitZ), Is.EqualTo(Mat3.Identity));
        }

        [Test]
        public void SlerpFollowsTheShortestArcAtConstantSpeed()
        {
            Quat a = Quat.YawRotation(0.2f), b = Quat.YawRotation(1.4f);
            for (int k = 0; k <= 10; k++)
            {
                float t = k / 10f;
                Quat s = Quat.Slerp(a, -b, t); // -b is the same rotation: must still take the short way
                Assert.That(MathTestUtil.QuatDistance(s, Quat.YawRotation(0.2f + 1.2f * t)), Is.LessThan(1e-5f));
            }
            Quat c = Quat.Slerp(a, a, 0.3f);
            Assert.That(MathTestUtil.QuatDistance(c, a), Is.LessThan(1e-6f));
        }

        [Test]
        public void YawRotationTurnsForwardToSinCos()
        {
            for (float yaw = -3f; yaw <= 3f; yaw += 0.5f)
            {
                Vec3 f = Quat.YawRotation(yaw) * Vec3.UnitZ;
                Assert.That(Vec3.Distance(f, new Vec3(MathF.Sin(yaw), 0, MathF.Cos(yaw))), Is.LessThan(1e-6f));
            }
        }
    }
}
