using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SignalBuilderTests
    {
        static readonly float[] Body = MakeBody();

        static float[] MakeBody()
        {
            var b = new float[22];
            b[0] = 1.75f;
            for (int i = 1; i < 22; i++) b[i] = 0.05f + 0.01f * i;
            return b;
        }

        static Quat RandomRotation(ref Pcg32 rng)
        {
            var q = new Quat((float)rng.NextGaussian(), (float)rng.NextGaussian(), (float)rng.NextGaussian(), (float)rng.NextGaussian());
            return Quat.NormalizeSafe(q);
        }

        static Vec3 RandomVec(ref Pcg32 rng, float scale) =>
            new Vec3((float)rng.NextGaussian() * scale, (float)rng.NextGaussian() * scale, (float)rng.NextGaussian() * scale);

        static float[] BuildOne(ref SignalBuilder b, DevicePose h, DevicePose l, DevicePose r)
        {
            var cond = new float[ConditionLayout.Size];
            b.Build(h, l, r, Body, cond, out _);
            return cond;
        }

        static DevicePose Pose(Vec3 p, Quat q, bool tracked = true) => new DevicePose(p, q, tracked, 0);

        [Test]
        public void SignalsAreUnchangedByGlobalYawAndHorizontalTranslation()
        {
            var rng = new Pcg32(31);
            for (int scene = 0; scene < 20; scene++)
            {
                float yaw = (float)(rng.NextDouble() * 2 * Math.PI - Math.PI);
                Quat g = Quat.YawRotation(yaw);
                var shift = new Vec3((float)rng.NextGaussian() * 3, 0f, (float)rng.NextGaussian() * 3);
                var a = new SignalBuilder();
                var b = new SignalBuilder();
                Vec3 basePos = new Vec3(0, 1.6f, 0) + RandomVec(ref rng, 1f);
                Quat headRot = RandomRotation(ref rng);
                for (int frame = 0; frame < 4; frame++)
                {
                    // A random walk of small per-frame motions, so the velocities are realistic and non-zero.
                    basePos = basePos + RandomVec(ref rng, 0.02f);
                    headRot = Quat.NormalizeSafe(Rotation.FromRotationVector(RandomVec(ref rng, 0.05f)) * headRot);
                    var h = Pose(basePos, headRot);
                    var l = Pose(basePos + RandomVec(ref rng, 0.4f), RandomRotation(ref rng), frame != 2);
                    var r = Pose(basePos + RandomVec(ref rng, 0.4f), RandomRotation(ref rng));
                    float[] c1 = BuildOne(ref a, h, l, r);
                    float[] c2 = BuildOne(ref b,
                        Pose(g * h.position + shift, g * h.rotation),
                        Pose(g * l.position + shift, g * l.rotation, l.isTracked),
                        Pose(g * r.position + shift, g * r.rotation));
                    for (int i = 0; i < ConditionLayout.Size; i++)
                        Assert.That(c2[i], Is.EqualTo(c1[i]).Within(2e-4f * Math.Max(1f, Math.Abs(c1[i]))),
                            $"scene {scene} frame {frame} element {i}");
                    if (frame == 3) Assert.That(Math.Abs(c1[ConditionLayout.HeadLinearVelocity]) + Math.Abs(c1[ConditionLayout.HeadAngularVelocity + 1]), Is.GreaterThan(0f));
                }
            }
        }

        [Test]
        public void HandComputedSignalsForAnHmdFacingPlusX()
        {
            // HMD at (1, 1.6, 2) turned 90 deg right (faces +X) and spinning about +Y at 60 deg/s; the left
            // controller 1 m in front of it (world +X) moving +X by 1 cm per tick; the right controller rolls
            // about world +X at 30 deg/s. In the canonical frame +X (the heading) is +Z.
            const float spinY = (float)(Math.PI / 3), rollX = (float)(Math.PI / 6);
            var builder = new SignalBuilder();
            float[] cond = null;
            for (int k = 0; k < 2; k++)
            {
                float time = k / 60f;
                Quat head = Quat.YawRotation((float)(Math.PI / 2) + spinY * time);
                var h = Pose(new Vec3(1, 1.6f, 2), head);
                var l = Pose(new Vec3(2 + 0.01f * k, 1.2f, 2), Quat.Identity);
                var r = Pose(new Vec3(1, 1.0f, 2.3f), Quat.AxisAngle(Vec3.UnitX, rollX * time));
                cond = BuildOne(ref builder, h, l, r);
                if (k == 0)
                    for (int i = 9; i < 15; i++) Assert.That(cond[i], Is.EqualTo(0f), "first tick has no velocity");
            }
            // The second tick's yaw is 90 + 1 deg; the canonical frame turns with it.
            double yaw = Math.PI / 2 + spinY / 60.0;
            float[] expectHead = { 0, 1.6f, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, spinY, 0 };
            for (int i = 0; i < 15; i++) Assert.That(cond[i], Is.EqualTo(expectHead[i]).Within(1e-4f), "head " + i);
            // Left position: world offset (1.01, -0.4, 0) from the head's floor point, seen from the heading yaw.
            double c = Math.Cos(yaw), s = Math.Sin(yaw);
            // inv(Y) maps world (x, z) to (x cos - z sin, x sin + z cos).
            Assert.That(cond[33], Is.EqualTo(1.01 * c).Within(1e-4));
            Assert.That(cond[34], Is.EqualTo(1.2).Within(1e-5));
            Assert.That(cond[35], Is.EqualTo(1.01 * s).Within(1e-4));
            // Left velocity: world (0.6, 0, 0) m/s.
            Assert.That(cond[36], Is.EqualTo(0.6 * c).Within(1e-3));
            Assert.That(cond[38], Is.EqualTo(0.6 * s).Within(1e-3));
            // Right angular velocity: world (rollX, 0, 0).
            Assert.That(cond[30], Is.EqualTo(rollX * c).Within(1e-3));
            Assert.That(cond[31], Is.EqualTo(0).Within(1e-4));
            Assert.That(cond[32], Is.EqualTo(rollX * s).Within(1e-3));
            Assert.That(cond[45], Is.EqualTo(1f));
            Assert.That(cond[46], Is.EqualTo(1f));
            for (int i = 0; i < 22; i++) Assert.That(cond[47 + i], Is.EqualTo(Body[i]));
        }

        [Test]
        public void MaskedControllerHasZeroPositionBlockAndRestartsItsVelocity()
        {
            var builder = new SignalBuilder();
            var h = Pose(new Vec3(0, 1.6f, 0), Quat.Identity);
            float[] c = null;
            for (int k = 0; k < 4; k++)
            {
                bool tracked = k != 1;
                var l = Pose(new Vec3(0.01f * k, 1, 0.3f), Quat.Identity, tracked);
                var r = Pose(new Vec3(0.01f * k, 1, 0.3f), Quat.Identity);
                c = BuildOne(ref builder, h, l, r);
                if (k == 1)
                {
                    for (int i = 33; i < 39; i++) Assert.That(c[i], Is.EqualTo(0f));
                    Assert.That(c[45], Is.EqualTo(0f));
                    Assert.That(c[42], Is.EqualTo(0.6f).Within(1e-4f), "the tracked right controller keeps its velocity");
                }
                if (k == 2)
                {
                    Assert.That(c[33], Is.EqualTo(0.02f).Within(1e-6f));
                    Assert.That(c[36], Is.EqualTo(0f), "no velocity on the first tracked tick after a masked one");
                    Assert.That(c[45], Is.EqualTo(1f));
                }
            }
            Assert.That(c[36], Is.EqualTo(0.6f).Within(1e-4f));
        }

        [Test]
        public void ResetZeroesTheNextVelocities()
        {
            var builder = new SignalBuilder();
            BuildOne(ref builder, Pose(new Vec3(0, 1.6f, 0), Quat.Identity), Pose(Vec3.Zero, Quat.Identity), Pose(Vec3.Zero, Quat.Identity));
            builder.Reset();
            Assert.That(builder.HasPrevious, Is.False);
            float[] c = BuildOne(ref builder, Pose(new Vec3(5, 1.6f, 0), Quat.YawRotation(1f)),
                Pose(new Vec3(1, 0, 0), Quat.YawRotation(2f)), Pose(new Vec3(0, 1, 0), Quat.YawRotation(-1f)));
            foreach (int offset in new[] { 9, 12, 21, 30, 36, 42 })
                for (int i = 0; i < 3; i++) Assert.That(c[offset + i], Is.EqualTo(0f), "offset " + offset);
        }

        [Test]
        public void LookingStraightDownKeepsTheHeadingOfTheFaceUp()
        {
            // Pitched 90 deg down after facing +X: forward is -Y and the top of the head points +X.
            Quat q = Quat.YawRotation((float)(Math.PI / 2)) * Quat.AxisAngle(Vec3.UnitX, (float)(Math.PI / 2));
            var f = CanonicalFrame.FromHmd(new Vec3(1, 1.5f, 1), q);
            Assert.That(f.yaw, Is.EqualTo((float)(Math.PI / 2)).Within(1e-4f));
            Assert.That(f.origin, Is.EqualTo(new Vec3(1, 0, 1)));
            Vec3 p = new Vec3(0.3f, 1.2f, -0.7f);
            Assert.That(Vec3.Distance(f.ToWorldPoint(f.ToCanonicalPoint(p)), p), Is.LessThan(1e-6f));
        }

        [Test]
        public void NonFiniteInputGivesFiniteSignals()
        {
            var builder = new SignalBuilder();
            var nan = new Vec3(float.NaN, 0, 0);
            var bad = new Quat(float.NaN, 0, 0, 1);
            float[] body = { float.PositiveInfinity };
            var cond = new float[ConditionLayout.Size];
            for (int k = 0; k < 2; k++)
            {
                builder.Build(Pose(nan, bad), Pose(nan, new Quat(0, 0, 0, 0)), Pose(new Vec3(1, 1, 1), bad), body, cond, out var frame);
                foreach (float v in cond) Assert.That(float.IsFinite(v), Is.True);
                Assert.That(cond[45], Is.EqualTo(0f));
                Assert.That(frame.rotation.IsFinite && frame.origin.IsFinite, Is.True);
            }
        }

        [Test]
        public void BuildAllocatesNothing()
        {
            var builder = new SignalBuilder();
            var cond = new float[ConditionLayout.Size];
            var h = Pose(new Vec3(0, 1.6f, 0), Quat.YawRotation(0.3f));
            var l = Pose(new Vec3(0.2f, 1.1f, 0.3f), Quat.YawRotation(1.3f));
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                h.position.x += 0.001f;
                builder.Build(h, l, l, Body, cond, out _);
            }, "SignalBuilder.Build");
        }

        [Test, Category("Golden")]
        public void MatchesTrainerGoldenSignals()
        {
            var golden = GoldenFile.Load("signals.txt");
            float[] body = golden.GetFloats("body");
            var builder = new SignalBuilder();
            var cond = new float[ConditionLayout.Size];
            int frames = 0;
            for (int i = 0; golden.Has("frame_" + i + "_devices"); i++)
            {
                float[] d = golden.GetFloats("frame_" + i + "_devices");
                var poses = new DevicePose[3];
                for (int k = 0; k < 3; k++)
                {
                    int o = 8 * k;
                    poses[k] = new DevicePose(new Vec3(d[o], d[o + 1], d[o + 2]), new Quat(d[o + 3], d[o + 4], d[o + 5], d[o + 6]), d[o + 7] > 0.5f, i / 60.0);
                }
                builder.Build(poses[0], poses[1], poses[2], body, cond, out _);
                double[] expected = golden.Get("frame_" + i + "_cond");
                Assert.That(expected.Length, Is.EqualTo(ConditionLayout.Size));
                for (int j = 0; j < ConditionLayout.Size; j++)
                    Assert.That(cond[j], Is.EqualTo(expected[j]).Within(2e-5 * Math.Max(1.0, Math.Abs(expected[j]))), $"frame {i} element {j}");
                frames++;
            }
            Assert.That(frames, Is.GreaterThan(1));
        }
    }
}
