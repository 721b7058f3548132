using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class PoseDecoderTests
    {
        struct Scene
        {
            public BodyShape shape;
            public Vec3 root;
            public CanonicalFrame frame;
            public DevicePose left, right;
        }

        static Scene RandomScene(Random rng, Quat[] local, float[] x, bool leftTracked = true, bool rightTracked = true)
        {
            var sc = new Scene();
            sc.shape = RandomPoses.Shape(rng);
            RandomPoses.Local(rng, sc.shape, local);
            sc.root = new Vec3((float)(rng.NextDouble() * 6 - 3), 0.9f, (float)(rng.NextDouble() * 6 - 3));
            Span<Vec3> pos = stackalloc Vec3[22];
            Span<Quat> glob = stackalloc Quat[22];
            ForwardKinematics.Compute(sc.shape, sc.root, Quat.Identity, local, pos, glob);
            sc.frame = CanonicalFrame.FromHmd(pos[15] + new Vec3(0, 0.1f, 0.1f), glob[15]);
            sc.left = RandomPoses.ControllerNear(rng, pos[20], leftTracked);
            sc.right = RandomPoses.ControllerNear(rng, pos[21], rightTracked);
            float[] contacts = { 1f, 0f, 0.25f, 0.75f };
            SampleEncoder.Encode(local, sc.root, sc.shape, sc.frame, sc.left, sc.right, contacts, x);
            return sc;
        }

        [Test]
        public void DecodeOfEncodeReproducesRandomPoses()
        {
            var rng = new Random(200);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            var pos = new Vec3[22];
            var glob = new Quat[22];
            // The exact inverse needs the hard reach: the legs' default soft reach eases a nearly straight leg in.
            IkSettings ik = IkSettings.Default;
            ik.leftLeg.softness = 0f;
            ik.rightLeg.softness = 0f;
            float worstPos = 0f, worstRot = 0f;
            for (int trial = 0; trial < 500; trial++)
            {
                Scene sc = RandomScene(rng, local, x, rng.NextDouble() < 0.7, rng.NextDouble() < 0.7);
                ForwardKinematics.Compute(sc.shape, sc.root, Quat.Identity, local, pos, glob);
                var pose = new BodyPose();
                PoseDecoder.Decode(x, sc.frame, sc.left, sc.right, sc.shape, ik, ref pose);
                for (int j = 0; j < 22; j++)
                {
                    worstPos = Math.Max(worstPos, Vec3.Distance(pose.Position(j), pos[j]));
                    worstRot = Math.Max(worstRot, MathTestUtil.QuatDistance(pose.Local(j), local[j]));
                    Assert.That(MathTestUtil.QuatDistance(pose.GlobalRotation(j), glob[j]), Is.LessThan(2e-4f));
                }
                Assert.That(Vec3.Distance(pose.rootPosition, sc.root), Is.LessThan(1e-4f));
                Assert.That(pose.Contact(3), Is.EqualTo(0.75f));
            }
            TestContext.WriteLine($"worst joint position error {worstPos:E2} m, worst local rotation component error {worstRot:E2}");
            Assert.That(worstPos, Is.LessThan(1e-4f));
            Assert.That(worstRot, Is.LessThan(2e-4f));
        }

        [Test]
        public void EncodedBlocksHaveTheirClosedFormMeaning()
        {
            // Rest pose facing +Z at the origin with the frame at yaw 0: rot6d of identity, relative positions are the
            // rest positions, twists cos 1 sin 0.
            BodyShape s = BodyShape.Default;
            var local = new Quat[22];
            for (int j = 0; j < 22; j++) local[j] = Quat.Identity;
            var x = new float[SampleLayout.Size];
            var dev = new DevicePose(new Vec3(0, 1, 0), Quat.Identity, true, 0);
            SampleEncoder.Encode(local, new Vec3(0, 0.94f, 0), s, CanonicalFrame.Identity, dev, dev, new float[4], x);
            Assert.That(x[SampleLayout.PelvisPosition + 1], Is.EqualTo(0.94f).Within(1e-6f));
            float[] id6 = { 1, 0, 0, 0, 1, 0 };
            for (int k = 0; k < 6; k++) Assert.That(x[SampleLayout.TorsoRotation(0) + k], Is.EqualTo(id6[k]).Within(1e-6f));
            Vec3 lw = s.RestPosition((int)Joint.LeftWrist);
            int rel = SampleLayout.RelativePosition(SampleLayout.RelativeIndexOf((int)Joint.LeftWrist));
            Assert.That(Vec3.Distance(new Vec3(x[rel], x[rel + 1], x[rel + 2]), lw), Is.LessThan(1e-6f));
            for (int i = 0; i < SampleLayout.TwistCount; i++)
            {
                Assert.That(x[SampleLayout.Twist(i)], Is.EqualTo(1f));
                Assert.That(x[SampleLayout.Twist(i) + 1], Is.EqualTo(0f));
            }
            int wic = SampleLayout.WristInControllerOf(0);
            Assert.That(Vec3.Distance(new Vec3(x[wic], x[wic + 1], x[wic + 2]), lw + new Vec3(0, 0.94f - 1f, 0)), Is.LessThan(1e-6f));
        }

        [Test]
        public void LayoutBlocksTileTheSampleExactly()
        {
            int[] starts = { SampleLayout.Contacts, SampleLayout.PelvisPosition, SampleLayout.TorsoRotations,
                SampleLayout.EndRotations, SampleLayout.RelativePositions, SampleLayout.WristInController, SampleLayout.Twists };
            int[] sizes = { 4, 3, 6 * 8, 6 * 4, 3 * 8, 6, 2 * 8 };
            int next = 0;
            for (int i = 0; i < starts.Length; i++) { Assert.That(starts[i], Is.EqualTo(next)); next += sizes[i]; }
            Assert.That(next, Is.EqualTo(SampleLayout.Size));
        }

        [Test]
        public void MaskedControllerIsIgnoredAndTrackedOnePullsTheWrist()
        {
            var rng = new Random(201);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            Scene sc = RandomScene(rng, local, x);
            IkSettings ik = IkSettings.Default;
            // Corrupt the network's wrist prediction; a tracked controller must still put the wrist back.
            int rel = SampleLayout.RelativePosition(SampleLayout.RelativeIndexOf((int)Joint.LeftWrist));
            x[rel] += 0.05f;
            var tracked = new BodyPose();
            PoseDecoder.Decode(x, sc.frame, sc.left, sc.right, sc.shape, ik, ref tracked);
            var fk = new BodyPose();
            fk.SetFromLocal(sc.shape, sc.root, local);
            Assert.That(Vec3.Distance(tracked.Position(20), fk.Position(20)), Is.LessThan(1e-4f));

            DevicePose farAway = sc.left; farAway.isTracked = false;
            DevicePose elsewhere = farAway; elsewhere.position = new Vec3(50, -3, 8);
            var m1 = new BodyPose(); var m2 = new BodyPose();
            PoseDecoder.Decode(x, sc.frame, farAway, sc.right, sc.shape, ik, ref m1);
            PoseDecoder.Decode(x, sc.frame, elsewhere, sc.right, sc.shape, ik, ref m2);
            for (int j = 0; j < 22; j++) Assert.That(m1.Position(j), Is.EqualTo(m2.Position(j)));
            Assert.That(Vec3.Distance(m1.Position(20), fk.Position(20)), Is.GreaterThan(0.02f), "masked: network wrist used");

            // Half weight: the wrist target lies midway (both ends reachable here).
            ik.leftArm.targetWeight = 0.5f;
            var half = new BodyPose();
            PoseDecoder.Decode(x, sc.frame, sc.left, sc.right, sc.shape, ik, ref half);
            Vec3 expectedWrist = Vec3.Lerp(m1.Position(20), fk.Position(20), 0.5f);
            Assert.That(Vec3.Distance(half.Position(20), expectedWrist), Is.LessThan(1e-4f));
        }

        [Test]
        public void BadInputsGiveAFinitePoseWithIntactBones()
        {
            var rng = new Random(202);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            Scene sc = RandomScene(rng, local, x);
            IkSettings ik = IkSettings.Default;
            var nanX = (float[])x.Clone();
            for (int i = 0; i < nanX.Length; i += 3) nanX[i] = float.NaN;
            nanX[50] = float.PositiveInfinity;
            var badFrame = new CanonicalFrame { origin = new Vec3(float.NaN, 0, 0), yaw = float.NaN, rotation = new Quat(0, 0, 0, 0) };
            DevicePose badCtrl = sc.left; badCtrl.position = new Vec3(float.NaN, 1, 1);
            var badShape = new BodyShape();
            var badIk = new IkSettings { leftArm = new LimbSettings(float.NaN, 200, -5, 0) };
            var cases = new (float[] x, CanonicalFrame f, DevicePose l, BodyShape s, IkSettings k)[]
            {
                (nanX, sc.frame, sc.left, sc.shape, ik),
                (new float[10], sc.frame, sc.left, sc.shape, ik),
                (new float[SampleLayout.Size], sc.frame, sc.left, sc.shape, ik),
                (x, badFrame, sc.left, sc.shape, ik),
                (x, sc.frame, badCtrl, sc.shape, ik),
                (x, sc.frame, sc.left, badShape, ik),
                (x, sc.frame, sc.left, sc.shape, badIk),
                (new float[0], badFrame, badCtrl, badShape, badIk),
            };
            foreach (var c in cases)
            {
                var pose = new BodyPose();
                PoseDecoder.Decode(c.x, c.f, c.l, sc.right, c.s, c.k, ref pose);
                BodyShape used = c.s.IsValid ? c.s : BodyShape.Default;
                for (int j = 0; j < 22; j++)
                {
                    Assert.That(pose.Position(j).IsFinite && pose.Local(j).IsFinite && pose.GlobalRotation(j).IsFinite, Is.True);
                    if (j > 0)
                        Assert.That(Vec3.Distance(pose.Position(j), pose.Position(Skeleton.Parent(j))),
                            Is.EqualTo(used.BoneLength(j)).Within(1e-5f));
                }
                for (int i = 0; i < 4; i++) Assert.That(pose.Contact(i), Is.InRange(0f, 1f));
            }
        }

        [Test]
        public void DecodeAllocatesNothing()
        {
            var rng = new Random(203);
            var local = new Quat[22];
            var x = new float[SampleLayout.Size];
            Scene sc = RandomScene(rng, local, x);
            IkSettings ik = IkSettings.Default;
            var pose = new BodyPose();
            AllocationMeter.AssertNoAllocation(5000, i =>
            {
                x[SampleLayout.PelvisPosition] = i * 1e-6f;
                PoseDecoder.Decode(x, sc.frame, sc.left, sc.right, sc.shape, ik, ref pose);
            }, "PoseDecoder.Decode");
            Assert.That(pose.Position(20).IsFinite, Is.True);
        }
    }
}
