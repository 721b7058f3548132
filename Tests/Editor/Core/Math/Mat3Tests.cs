using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class Mat3Tests
    {
        [Test]
        public void MatrixOfQuaternionRotatesVectorsLikeTheQuaternion()
        {
            var rng = new Random(1);
            for (int i = 0; i < 1000; i++)
            {
                Quat q = MathTestUtil.RandomQuat(rng);
                Vec3 v = MathTestUtil.RandomUnit(rng) * 2f;
                Assert.That(Vec3.Distance(Mat3.FromQuat(q) * v, q * v), Is.LessThan(1e-5f));
            }
        }

        [Test]
        public void QuaternionMatrixRoundTripCoversAllShepperdBranches()
        {
            var rng = new Random(2);
            for (int i = 0; i < 2000; i++)
            {
                Quat q = MathTestUtil.RandomQuat(rng);
                Assert.That(MathTestUtil.QuatDistance(Mat3.ToQuat(Mat3.FromQuat(q)), q), Is.LessThan(2e-6f));
            }
            // Half turns about each axis force the x, y and z pivots; identity the trace pivot.
            Quat[] halfTurns = { new Quat(1, 0, 0, 0), new Quat(0, 1, 0, 0), new Quat(0, 0, 1, 0), Quat.Identity,
                Quat.NormalizeSafe(new Quat(1, 1, 0, 0)), Quat.NormalizeSafe(new Quat(0, 1, 1, 0.001f)) };
            foreach (Quat q in halfTurns)
                Assert.That(MathTestUtil.QuatDistance(Mat3.ToQuat(Mat3.FromQuat(q)), q), Is.LessThan(2e-6f), q.ToString());
        }

        [Test]
        public void NinetyDegreesAboutYHasTheClosedFormColumns()
        {
            Mat3 m = Mat3.FromQuat(Quat.YawRotation(MathF.PI / 2));
            // Column k is the image of axis k: X -> -Z, Y -> Y, Z -> X.
            Assert.That(Vec3.Distance(m.Column0, new Vec3(0, 0, -1)), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(m.Column1, Vec3.UnitY), Is.LessThan(1e-6f));
            Assert.That(Vec3.Distance(m.Column2, Vec3.UnitX), Is.LessThan(1e-6f));
        }

        [Test]
        public void RodriguesMatchesQuaternionRotation()
        {
            var rng = new Random(3);
            for (int i = 0; i < 1000; i++)
            {
                Vec3 axis = MathTestUtil.RandomUnit(rng) * (float)(0.2 + rng.NextDouble() * 3);
                float angle = (float)((rng.NextDouble() * 2 - 1) * 2 * Math.PI);
                Mat3 r = Mat3.Rodrigues(axis, angle);
                Mat3 q = Mat3.FromQuat(Rotation.FromAxisAngle(axis, angle));
                Assert.That(MathTestUtil.MatDistance(r, q), Is.LessThan(1e-5f));
                Assert.That(r.Determinant, Is.EqualTo(1f).Within(1e-5f));
            }
            Assert.That(Mat3.Rodrigues(Vec3.Zero, 1f), Is.EqualTo(Mat3.Identity));
        }

        [Test]
        public void MultiplyAndTransposeFollowRotationAlgebra()
        {
            var rng = new Random(4);
            for (int i = 0; i < 200; i++)
            {
                Quat a = MathTestUtil.RandomQuat(rng), b = MathTestUtil.RandomQuat(rng);
                Mat3 ab = Mat3.FromQuat(a) * Mat3.FromQuat(b);
                Assert.That(MathTestUtil.MatDistance(ab, Mat3.FromQuat(a * b)), Is.LessThan(1e-5f));
                Mat3 ident = Mat3.FromQuat(a) * Mat3.Transpose(Mat3.FromQuat(a));
                Assert.That(MathTestUtil.MatDistance(ident, Mat3.Identity), Is.LessThan(1e-5f));
            }
        }
    }
}
