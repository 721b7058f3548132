using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The decoder's head anchor (model.md step 2b) on encoded random poses: the HMD moved away from the
    /// encoded head.</summary>
    public class HeadAnchorTests
    {
        static void Scene(Random rng, Quat[] local, float[] x, out BodyShape shape, out CanonicalFrame frame,
            out DevicePose hmd, out DevicePose left, out DevicePose right, out Vec3[] truth)
        {
            shape = RandomPoses.Shape(rng);
            RandomPoses.Local(rng, shape, local);
            var root = new Vec3((float)(rng.NextDouble() * 6 - 3), 0.9f, (float)(rng.NextDouble() * 6 - 3));
            truth = new Vec3[22];
            var glob = new Quat[22];
            ForwardKinematics.Compute(shape, root, Quat.Identity, local, truth, glob);
            Vec3 eyes = truth[(int)Joint.Head] + glob[(int)Joint.Head] * (HeadAnchor.EyeOffset * (shape.Height / HeadAnchor.NominalHeight));
            hmd = new DevicePose(eyes, glob[(int)Joint.Head], true, 0);
            frame = CanonicalFrame.FromHmd(hmd.position, hmd.rotation);
            left = RandomPoses.ControllerNear(rng, truth[20], true);
            right = RandomPoses.ControllerNear(rng, truth[21], true);
            SampleEncoder.Encode(local, root, shape, frame, left, right, new float[4], x);
        }

        [Test]
        public void HeadFromHmdInvertsTheEyeOffset()
        {
            var rng = new Random(3);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            for (int i = 0; i < 100; i++)
            {
                Scene(rng, local, x, out BodyShape shape, out _, out DevicePose hmd, out _, out _, out Vec3[] truth);
                Vec3 head = HeadAnchor.HeadFromHmd(hmd.position, hmd.rotation, shape);
                Assert.That(Vec3.Distance(head, truth[(int)Joint.Head]), Is.LessThan(1e-5f));
            }
            Assert.That(HeadAnchor.HeadFromHmd(new Vec3(float.NaN, 0, 0), Quat.Identity, BodyShape.Default).IsFinite, Is.False);
            Assert.That(HeadAnchor.HeadFromHmd(Vec3.Zero, new Quat(0, 0, 0, 0), BodyShape.Default).IsFinite, Is.False);
        }

        [Test]
        public void AnchorPutsTheHeadOnTheHmdAndKeepsReachableFeetAndHands()
        {
            var rng = new Random(11);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            IkSettings ik = IkSettings.Default;
            int checkedFeet = 0;
            for (int i = 0; i < 300; i++)
            {
                Scene(rng, local, x, out BodyShape shape, out CanonicalFrame frame, out DevicePose hmd,
                    out DevicePose left, out DevicePose right, out Vec3[] truth);
                // The network put the head elsewhere: move the HMD instead, by up to 8 cm (down and sideways).
                var shift = new Vec3((float)(rng.NextDouble() - 0.5) * 0.08f, -(float)rng.NextDouble() * 0.08f,
                    (float)(rng.NextDouble() - 0.5) * 0.08f);
                var moved = new DevicePose(hmd.position + shift, hmd.rotation, true, 0);
                var free = new BodyPose();
                var anchored = new BodyPose();
                PoseDecoder.Decode(x, frame, left, right, shape, ik, ref free);
                PoseDecoder.Decode(x, frame, moved, left, right, shape, ik, ref anchored);
                Vec3 target = HeadAnchor.HeadFromHmd(moved.position, moved.rotation, shape);
                Assert.That(Vec3.Distance(anchored.Position((int)Joint.Head), target), Is.LessThan(2e-5f), $"trial {i}");
                Assert.That(Vec3.Distance(anchored.Position((int)Joint.Head), truth[(int)Joint.Head] + shift), Is.LessThan(1e-4f));
                // The wrists still follow their controllers where the moved shoulders can reach them: the anchor
                // moved the shoulders, not the targets.
                for (int side = 0; side < 2; side++)
                {
                    int shoulder = 16 + side, elbow = 18 + side, wrist = 20 + side;
                    float need = Vec3.Distance(anchored.Position(shoulder), free.Position(wrist));
                    float reach = (shape.BoneLength(elbow) + shape.BoneLength(wrist)) * 0.999f;
                    if (need < reach && need > 0.05f)
                        Assert.That(Vec3.Distance(anchored.Position(wrist), free.Position(wrist)), Is.LessThan(1e-4f),
                            $"trial {i} wrist {wrist}");
                }
                // A lowered pelvis keeps the feet where they were while the legs can still reach them.
                for (int side = 0; side < 2; side++)
                {
                    int hip = side == 0 ? 1 : 2, ankle = side == 0 ? 7 : 8;
                    float need = Vec3.Distance(anchored.Position(hip), truth[ankle]);
                    // Reachable: short of the soft zone, where the default legs ease the last 1% of their reach in.
                    float reach = (shape.BoneLength(hip + 3) + shape.BoneLength(ankle)) *
                                  (LimbSettings.DefaultMaxReach - LimbSettings.DefaultLegSoftness);
                    float shortest = MathF.Abs(shape.BoneLength(hip + 3) - shape.BoneLength(ankle)) + 0.05f;
                    float needFree = Vec3.Distance(free.Position(hip), truth[ankle]);
                    if (need < reach && needFree < reach && need > shortest)
                    {
                        Assert.That(Vec3.Distance(anchored.Position(ankle), free.Position(ankle)), Is.LessThan(1e-4f),
                            $"trial {i} ankle {ankle}");
                        checkedFeet++;
                    }
                }
            }
            Assert.That(checkedFeet, Is.GreaterThan(100), "too few reachable feet: the scene generator changed");
        }

        [Test]
        public void WeightZeroOrANonFiniteHmdDecodesAsWithoutAnchor()
        {
            var rng = new Random(12);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            for (int i = 0; i < 50; i++)
            {
                Scene(rng, local, x, out BodyShape shape, out CanonicalFrame frame, out DevicePose hmd,
                    out DevicePose left, out DevicePose right, out _);
                var moved = new DevicePose(hmd.position + new Vec3(0.03f, -0.05f, 0.02f), hmd.rotation, true, 0);
                var free = new BodyPose();
                PoseDecoder.Decode(x, frame, left, right, shape, IkSettings.Default, ref free);
                IkSettings off = IkSettings.Default;
                off.headAnchorWeight = 0f;
                var a = new BodyPose();
                PoseDecoder.Decode(x, frame, moved, left, right, shape, off, ref a);
                var nanHmd = new DevicePose(new Vec3(float.NaN, 1f, 0f), hmd.rotation, true, 0);
                var b = new BodyPose();
                PoseDecoder.Decode(x, frame, nanHmd, left, right, shape, IkSettings.Default, ref b);
                for (int j = 0; j < 22; j++)
                {
                    Assert.That(a.Position(j), Is.EqualTo(free.Position(j)));
                    Assert.That(b.Position(j), Is.EqualTo(free.Position(j)));
                }
                // Half weight: the head moves half way.
                IkSettings half = IkSettings.Default;
                half.headAnchorWeight = 0.5f;
                var c = new BodyPose();
                PoseDecoder.Decode(x, frame, moved, left, right, shape, half, ref c);
                Vec3 target = HeadAnchor.HeadFromHmd(moved.position, moved.rotation, shape);
                Vec3 midway = (free.Position((int)Joint.Head) + target) * 0.5f;
                Assert.That(Vec3.Distance(c.Position((int)Joint.Head), midway), Is.LessThan(2e-5f));
            }
        }

        [Test]
        public void UnsetSettingsMeanTheDefaultAnchor()
        {
            Assert.That(default(IkSettings).IsUnset, Is.True);
            Assert.That(default(IkSettings).SanitizedHeadAnchorWeight, Is.EqualTo(1f));
            IkSettings s = IkSettings.Default;
            s.headAnchorWeight = float.NaN;
            Assert.That(s.SanitizedHeadAnchorWeight, Is.EqualTo(1f));
            s.headAnchorWeight = 3f;
            Assert.That(s.SanitizedHeadAnchorWeight, Is.EqualTo(1f));
            s.headAnchorWeight = -1f;
            Assert.That(s.SanitizedHeadAnchorWeight, Is.EqualTo(0f));
        }
    }
}
