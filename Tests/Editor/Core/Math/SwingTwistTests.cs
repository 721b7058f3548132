using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SwingTwistTests
    {
        [Test]
        public void DecomposeThenComposeGivesTheOriginal()
        {
            var rng = new Random(20);
            for (int i = 0; i < 2000; i++)
            {
                Quat q = MathTestUtil.RandomQuat(rng);
                Vec3 n = MathTestUtil.RandomUnit(rng) * 0.4f;
                SwingTwist.Decompose(q, n, out Quat swing, out Quat twist);
                Assert.That(MathTestUtil.QuatDistance(SwingTwist.Compose(swing, twist), q), Is.LessThan(2e-6f));
                Vec3 nu = n / n.Length;
                // Twist is about n; swing's axis is perpendicular to n, and swing moves n where q does.
                Assert.That(Vec3.Distance(twist * nu, nu), Is.LessThan(1e-5f));
                Assert.That(Math.Abs(swing.x * nu.x + swing.y * nu.y + swing.z * nu.z), Is.LessThan(1e-5f));
                Assert.That(Vec3.Distance(swing * nu, q * nu), Is.LessThan(1e-5f));
                // TwistAngle rebuilds the twist: R(n, theta) == twist.
                float theta = SwingTwist.TwistAngle(q, n);
                Assert.That(MathTestUtil.QuatDistance(Rotation.FromAxisAngle(n, theta), twist), Is.LessThan(2e-6f));
                Assert.That(MathTestUtil.QuatDistance(SwingTwist.Compose(swing, n, theta), q), Is.LessThan(2e-6f));
            }
        }

        [Test]
        public void TwistOfAKnownCompositionIsRecovered()
        {
            // q = swing(about X, 0.8) * twist(about Y, 1.1): the twist about Y is exactly 1.1.
            Quat q = Quat.AxisAngle(Vec3.UnitX, 0.8f) * Quat.AxisAngle(Vec3.UnitY, 1.1f);
            Assert.That(SwingTwist.TwistAngle(q, Vec3.UnitY * 5), Is.EqualTo(1.1f).Within(1e-6f));
            float thetaNeg = SwingTwist.TwistAngle(-q, Vec3.UnitY);
            Assert.That(MathF.Cos(thetaNeg), Is.EqualTo(MathF.Cos(1.1f)).Within(1e-6f));
            Assert.That(MathF.Sin(thetaNeg), Is.EqualTo(MathF.Sin(1.1f)).Within(1e-6f));
        }

        [Test]
        public void HalfTurnPerpendicularToTheAxisHasIdentityTwist()
        {
            Quat q = Quat.AxisAngle(Vec3.UnitX, MathF.PI);
            q.w = 0f;
            SwingTwist.Decompose(q, Vec3.UnitY, out Quat swing, out Quat twist);
            Assert.That(twist, Is.EqualTo(Quat.Identity));
            Assert.That(MathTestUtil.QuatDistance(swing, q), Is.LessThan(1e-6f));
            Assert.That(SwingTwist.TwistAngle(q, Vec3.UnitY), Is.EqualTo(0f));
            SwingTwist.Decompose(q, Vec3.Zero, out swing, out twist);
            Assert.That(twist, Is.EqualTo(Quat.Identity));
        }
    }
}
