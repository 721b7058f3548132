using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class BodyShapeTests
    {
        [Test]
        public void DefaultIsAValidAdultOfOneSeventy()
        {
            BodyShape s = BodyShape.Default;
            Assert.That(s.IsValid, Is.True);
            // By hand: head 0.12+0.14+0.06+0.23+0.11 = 0.66 above the pelvis, feet 0.09+0.42+0.43 = 0.94 below.
            Assert.That(s.Height, Is.EqualTo(0.66f + 0.94f + 0.10f).Within(1e-5f));
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                if (!Skeleton.IsMainChild(j)) continue;
                Vec3 dir = s[j] / s[j].Length;
                Assert.That(Vec3.Distance(dir, Skeleton.RestDirection(Skeleton.Parent(j))), Is.LessThan(1e-6f), Skeleton.Name(j));
            }
            Assert.That(s[(int)Joint.LeftHip].x, Is.LessThan(0f), "left is -X");
            Assert.That(s[(int)Joint.RightCollar].x, Is.GreaterThan(0f));
        }

        [Test]
        public void ConditionFeaturesAreHeightThenBoneLengths()
        {
            BodyShape s = BodyShape.Default.Scaled(1.1f);
            Span<float> f = stackalloc float[BodyShape.ConditionFeatureCount];
            s.WriteConditionFeatures(f);
            Assert.That(f[0], Is.EqualTo(1.6f * 1.1f + 0.10f).Within(1e-5f));
            Assert.That(f[(int)Joint.LeftElbow], Is.EqualTo(0.26f * 1.1f).Within(1e-6f));
            Assert.That(f[(int)Joint.LeftHip], Is.EqualTo(new Vec3(-0.09f, -0.09f, -0.01f).Length * 1.1f).Within(1e-6f));
        }

        [Test]
        public void OffsetsRoundTripThroughFloatsAndLengths()
        {
            BodyShape s = BodyShape.Default;
            Span<float> flat = stackalloc float[66];
            s.WriteOffsets(flat);
            BodyShape t = BodyShape.FromOffsets(flat);
            for (int j = 0; j < 22; j++) Assert.That(t[j], Is.EqualTo(s[j]));
            Span<float> lengths = stackalloc float[22];
            for (int j = 0; j < 22; j++) lengths[j] = s.BoneLength(j);
            BodyShape u = BodyShape.FromBoneLengths(lengths, s[1], s[2], s[13], s[14]);
            for (int j = 0; j < 22; j++) Assert.That(Vec3.Distance(u[j], s[j]), Is.LessThan(1e-6f));
        }

        [Test]
        public void InvalidShapesAreDetected()
        {
            BodyShape s = BodyShape.Default;
            s[5] = new Vec3(float.NaN, 0, 0);
            Assert.That(s.IsValid, Is.False);
            s = BodyShape.Default;
            s[20] = Vec3.Zero;
            Assert.That(s.IsValid, Is.False);
            Assert.That(new BodyShape().IsValid, Is.False);
        }

        [Test]
        public void MainChildrenAreProjectedOntoTheRestDirection()
        {
            BodyShape s = BodyShape.Default;
            s[(int)Joint.LeftKnee] = new Vec3(0.03f, -0.4f, 0.04f);
            BodyShape t = s.WithMainChildrenAlongRest();
            Assert.That(t[(int)Joint.LeftKnee].y, Is.EqualTo(-s[(int)Joint.LeftKnee].Length).Within(1e-6f));
            Assert.That(t[(int)Joint.LeftKnee].x, Is.EqualTo(0f));
            Assert.That(t[(int)Joint.LeftHip], Is.EqualTo(s[(int)Joint.LeftHip]));
        }
    }
}
