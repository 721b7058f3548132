using EgoMDM.Core;
using System;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class QuatTests
    {
        [Test]
        public void RotatingByComposedQuaternionsEqualsRotatingInSequence()
        {
            var a = Quat.AxisAngle(Vec3.UnitY, 0.7f);
            var b = Quat.AxisAngle(Vec3.NormalizeOr(new Vec3(1, 2, 3), Vec3.UnitX), -1.1f);
            var v = new Vec3(0.3f, -0.2f, 0.9f);
            var seq = a * (b * v);
            var comp = (a * b) * v;
            Assert.That(Vec3.Distance(seq, comp), Is.LessThan(1e-6f));
        }

        [Test]
        public void YawOfNinetyDegreesTurnsForwardToRight()
        {
            // Unity: a positive rotation about +Y turns +Z (forward) towards +X (right).
            var r = Quat.AxisAngle(Vec3.UnitY, MathF.PI / 2) * Vec3.UnitZ;
            Assert.That(Vec3.Distance(r, Vec3.UnitX), Is.LessThan(1e-6f));
        }
    }
}
