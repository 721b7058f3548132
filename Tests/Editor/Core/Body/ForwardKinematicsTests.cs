using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class ForwardKinematicsTests
    {
        [Test]
        public void RestPoseStacksTheOffsets()
        {
            BodyShape s = BodyShape.Default;
            Span<Quat> local = stackalloc Quat[22];
            for (int j = 0; j < 22; j++) local[j] = Quat.Identity;
            Span<Vec3> pos = stackalloc Vec3[22];
            Span<Quat> rot = stackalloc Quat[22];
            var root = new Vec3(1, 0.94f, -2);
            ForwardKinematics.Compute(s, root, Quat.Identity, local, pos, rot);
            for (int j = 0; j < 22; j++) Assert.That(Vec3.Distance(pos[j], root + s.RestPosition(j)), Is.LessThan(1e-6f));
            Assert.That(pos[(int)Joint.LeftFoot].y, Is.EqualTo(0f).Within(1e-6f), "default feet touch y=0 at root 0.94");
        }

        [Test]
        public void MatchesAnIndependentMatrixForwardKinematics()
        {
            var rng = new Random(30);
            BodyShape s = BodyShape.Default;
            Span<Quat> local = stackalloc Quat[22];
            Span<Vec3> pos = stackalloc Vec3[22];
            Span<Quat> rot = stackalloc Quat[22];
            var gm = new Mat3[22];
            var gp = new Vec3[22];
            for (int trial = 0; trial < 50; trial++)
            {
                for (int j = 0; j < 22; j++) local[j] = MathTestUtil.RandomQuat(rng);
                Quat rootRot = MathTestUtil.RandomQuat(rng);
                var root = new Vec3(0.3f, 1f, 0.2f);
                ForwardKinematics.Compute(s, root, rootRot, local, pos, rot);
                // Rodrigues matrices from the axis-angle of each local rotation, composed as matrices.
                for (int j = 0; j < 22; j++)
                {
                    Rotation.ToAxisAngle(local[j], out Vec3 axis, out float angle);
                    Mat3 lm = Mat3.Rodrigues(axis, angle);
                    if (j == 0)
                    {
                        Rotation.ToAxisAngle(rootRot, out Vec3 ra, out float rang);
                        gm[0] = Mat3.Rodrigues(ra, rang) * lm;
                        gp[0] = root;
                        continue;
                    }
                    int p = Skeleton.Parent(j);
                    gm[j] = gm[p] * lm;
                    gp[j] = gp[p] + gm[p] * s[j];
                }
                for (int j = 0; j < 22; j++)
                {
                    Assert.That(Vec3.Distance(pos[j], gp[j]), Is.LessThan(2e-5f), Skeleton.Name(j));
                    Assert.That(MathTestUtil.MatDistance(Mat3.FromQuat(rot[j]), gm[j]), Is.LessThan(2e-5f));
                }
            }
        }
    }
}
