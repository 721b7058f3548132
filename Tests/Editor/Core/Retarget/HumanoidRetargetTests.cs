using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class HumanoidRetargetTests
    {
        const int N = Skeleton.JointCount;

        /// <summary>The body model's own rest pose as an avatar: joints at the shape's rest positions, standing on y = 0.</summary>
        internal static AvatarRestPose BodyAsAvatar(in BodyShape shape, Random rng = null, float scale = 1f)
        {
            var rest = new AvatarRestPose();
            float lift = -MathF.Min(shape.RestPosition(10).y, shape.RestPosition(11).y);
            for (int j = 0; j < N; j++)
            {
                Vec3 p = (shape.RestPosition(j) + new Vec3(0f, lift, 0f)) * scale;
                rest.SetBone(j, p, rng != null ? MathTestUtil.RandomQuat(rng) : Quat.Identity);
            }
            return rest;
        }

        /// <summary>
        /// An avatar in an A-pose with its own proportions and arbitrary bone axes: every bone's rest direction turned
        /// away from the body model's (arms 40 degrees down, legs apart, feet pointing out), random bind rotations.
        /// </summary>
        static AvatarRestPose APoseAvatar(Random rng)
        {
            var local = new Quat[N];
            for (int j = 0; j < N; j++) local[j] = MathTestUtil.RandomQuatWithin(rng, 0.25f);
            local[0] = Quat.Identity;
            local[16] = Rotation.FromAxisAngle(Vec3.UnitZ, 0.7f);   // left arm down
            local[17] = Rotation.FromAxisAngle(Vec3.UnitZ, -0.7f);  // right arm down
            local[10] = local[11] = Quat.Identity;
            BodyShape shape = RandomPoses.Shape(rng);
            var pos = new Vec3[N]; var glob = new Quat[N];
            ForwardKinematics.Compute(shape, Vec3.Zero, Quat.Identity, local, pos, glob);
            float lift = -MathF.Min(pos[10].y, pos[11].y);
            var rest = new AvatarRestPose();
            for (int j = 0; j < N; j++) rest.SetBone(j, pos[j] + new Vec3(0f, lift, 0f), MathTestUtil.RandomQuat(rng));
            return rest;
        }

        internal static BodyPose RandomPose(Random rng, in BodyShape shape)
        {
            var local = new Quat[N];
            RandomPoses.Local(rng, shape, local);
            var pose = new BodyPose();
            pose.SetFromLocal(shape, new Vec3((float)rng.NextDouble() - 0.5f, 0.9f, (float)rng.NextDouble() - 0.5f), local);
            return pose;
        }

        internal static HumanoidRetarget Create(in AvatarRestPose rest)
        {
            Assert.IsTrue(HumanoidRetarget.TryCreate(rest, out HumanoidRetarget r, out string error), error);
            Assert.IsNull(error);
            return r;
        }

        /// <summary>
        /// The avatar's bone positions in its root space as Unity's transform hierarchy computes them: each present
        /// bone keeps its rest offset in its present parent's local frame.
        /// </summary>
        internal static Vec3[] AvatarFk(in AvatarRestPose rest, Quat[] bones, Vec3 hips)
        {
            var q = new Vec3[N];
            q[0] = hips;
            for (int j = 1; j < N; j++)
            {
                if (!rest.Has(j)) continue;
                int p = Skeleton.Parent(j);
                while (!rest.Has(p)) p = Skeleton.Parent(p);
                Vec3 localOffset = Quat.Inverse(rest.Rotation(p)) * (rest.Position(j) - rest.Position(p));
                q[j] = q[p] + bones[p] * localOffset;
            }
            return q;
        }

        /// <summary>Largest angle (rad) between each present avatar bone and the body's bone to the same child joint.</summary>
        static float WorstDirection(in AvatarRestPose rest, Vec3[] avatar, in BodyPose pose, out int count)
        {
            float worst = 0f; count = 0;
            for (int c = 1; c < N; c++)
            {
                if (!rest.Has(c)) continue;
                int p = Skeleton.Parent(c);
                while (!rest.Has(p)) p = Skeleton.Parent(p);
                // Only the bone along the main-child chain has a direction the body defines (not hips or collars
                // from their parent, which sit where the avatar puts them).
                int m = Skeleton.MainChild(p);
                while (m >= 0 && !rest.Has(m)) m = Skeleton.MainChild(m);
                if (m != c) continue;
                Vec3 a = Vec3.NormalizeOr(avatar[c] - avatar[p], Vec3.Zero);
                Vec3 b = Vec3.NormalizeOr(pose.Position(c) - pose.Position(p), Vec3.Zero);
                worst = MathF.Max(worst, Vec3.Distance(a, b));
                count++;
            }
            return worst;
        }

        [Test]
        public void TheBodyModelsOwnRestPoseReproducesTheGlobalRotations()
        {
            var rng = new Random(1);
            for (int trial = 0; trial < 20; trial++)
            {
                BodyShape shape = RandomPoses.Shape(rng);
                HumanoidRetarget r = Create(BodyAsAvatar(shape));
                BodyPose pose = RandomPose(rng, shape);
                var bones = new Quat[N];
                r.Apply(pose, shape, RetargetMode.ScaleAvatarToUser, bones, out _, out float scale);
                Assert.AreEqual(1f, scale, 1e-5f);
                for (int j = 0; j < N; j++)
                    Assert.Less(MathTestUtil.QuatDistance(pose.GlobalRotation(j), bones[j]), 2e-6f, "joint " + j);
            }
        }

        [Test]
        public void AnyBoneAxesGiveTheBodysBoneDirections()
        {
            var rng = new Random(2);
            for (int trial = 0; trial < 30; trial++)
            {
                BodyShape user = RandomPoses.Shape(rng);
                AvatarRestPose rest = trial % 2 == 0 ? BodyAsAvatar(RandomPoses.Shape(rng), rng) : APoseAvatar(rng);
                HumanoidRetarget r = Create(rest);
                BodyPose pose = RandomPose(rng, user);
                var bones = new Quat[N];
                r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones, out Vec3 hips, out float scale);
                Assert.AreEqual(1f, scale);
                float worst = WorstDirection(rest, AvatarFk(rest, bones, hips), pose, out int count);
                Assert.AreEqual(17, count, "bones along a main-child chain");
                Assert.Less(worst, 1e-5f, "trial " + trial);
            }
        }

        [Test]
        public void TheTwistFollowsTheBodysForwardHint()
        {
            // Beyond directions: the avatar bone's rest frame (child direction, forward hint) maps onto the body's
            // bone frame, so a pure twist of the body's forearm turns the avatar's hand.
            var rng = new Random(3);
            AvatarRestPose rest = APoseAvatar(rng);
            HumanoidRetarget r = Create(rest);
            BodyShape user = BodyShape.Default;
            var local = new Quat[N];
            for (int j = 0; j < N; j++) local[j] = Quat.Identity;
            var pose = new BodyPose();
            pose.SetFromLocal(user, new Vec3(0f, 0.95f, 0f), local);
            var bones0 = new Quat[N];
            r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones0, out _, out _);
            local[18] = Rotation.FromAxisAngle(new Vec3(-1f, 0f, 0f), 0.8f); // twist about the left forearm
            pose.SetFromLocal(user, new Vec3(0f, 0.95f, 0f), local);
            var bones1 = new Quat[N];
            r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones1, out _, out _);
            // The avatar's forearm and hand turned by the same 0.8 rad about the forearm's direction.
            Assert.AreEqual(0.8f, Quat.Angle(bones0[18], bones1[18]), 1e-4f);
            Assert.AreEqual(0.8f, Quat.Angle(bones0[20], bones1[20]), 1e-4f);
            Vec3[] q0 = AvatarFk(rest, bones0, Vec3.Zero);
            Vec3 avatarForearm = Vec3.NormalizeOr(q0[20] - q0[18], Vec3.Zero);
            Quat delta = bones1[18] * Quat.Inverse(bones0[18]);
            Assert.Less(Vec3.Distance(delta * avatarForearm, avatarForearm), 1e-5f, "the turn is about the forearm");
        }

        [Test]
        public void AScaledAvatarGivesScaledPositions()
        {
            var rng = new Random(4);
            foreach (float k in new[] { 0.5f, 0.8f, 1.3f, 2f })
            {
                BodyShape user = RandomPoses.Shape(rng);
                AvatarRestPose rest = BodyAsAvatar(user, rng, k);
                HumanoidRetarget r = Create(rest);
                Assert.AreEqual(k * (user.Height - BodyShape.HeightMargin) + BodyShape.HeightMargin, r.AvatarHeight, 1e-4f);
                BodyPose pose = RandomPose(rng, user);
                var bones = new Quat[N];
                r.Apply(pose, user, RetargetMode.ScaleAvatarToUser, bones, out Vec3 hips, out float scale);
                Assert.AreEqual(1f / k, scale, 1e-5f);
                // Scaled by avatarScale, the avatar's joints land on the body's.
                Vec3[] q = AvatarFk(rest, bones, hips);
                for (int j = 0; j < N; j++)
                    Assert.Less(Vec3.Distance(q[j] * scale, pose.Position(j)), 1e-5f, "k " + k + " joint " + j);

                // Keeping the avatar's proportions: no scale, every joint k times the body's above the floor (the
                // hips height follows the leg ratio k), while the hips stay above the user's pelvis.
                r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones, out hips, out scale);
                Assert.AreEqual(1f, scale);
                Vec3 pelvis = pose.Position(0);
                Assert.Less(Vec3.Distance(hips, new Vec3(pelvis.x, k * pelvis.y, pelvis.z)), 1e-5f);
                q = AvatarFk(rest, bones, hips);
                for (int j = 0; j < N; j++)
                    Assert.Less(Vec3.Distance(q[j] - hips, (pose.Position(j) - pelvis) * k), 1e-5f, "keep, k " + k + " joint " + j);
            }
        }

        [Test]
        public void MissingOptionalBonesStillGiveTheRightDirections()
        {
            var rng = new Random(5);
            int[][] missing =
            {
                new[] { 9 }, new[] { 6 }, new[] { 6, 9 }, new[] { 12 }, new[] { 13, 14 }, new[] { 10, 11 },
                new[] { 6, 9, 12, 13, 14, 10, 11 }, new[] { 9, 12 },
            };
            foreach (int[] set in missing)
            {
                for (int trial = 0; trial < 6; trial++)
                {
                    BodyShape user = RandomPoses.Shape(rng);
                    AvatarRestPose rest = trial % 2 == 0 ? BodyAsAvatar(RandomPoses.Shape(rng), rng) : APoseAvatar(rng);
                    foreach (int j in set) rest.SetMissing(j);
                    HumanoidRetarget r = Create(rest);
                    foreach (int j in set) Assert.IsFalse(r.Has(j));
                    BodyPose pose = RandomPose(rng, user);
                    var bones = new Quat[N];
                    r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones, out Vec3 hips, out _);
                    float worst = WorstDirection(rest, AvatarFk(rest, bones, hips), pose, out int count);
                    Assert.GreaterOrEqual(count, 10);
                    Assert.Less(worst, 1e-5f, "missing " + string.Join(",", set) + " trial " + trial);
                }
            }
        }

        [Test]
        public void MissingOptionalBonesKeepThePoseOnTheBodysOwnRest()
        {
            // With the body model's own rest as the avatar, every present bone (leaves included) takes the body's
            // global rotation, whichever optional bones are absent, except the bone aimed past a gap; and that one
            // is exact when the gap's bones are not bent.
            var rng = new Random(6);
            BodyShape user = RandomPoses.Shape(rng);
            AvatarRestPose rest = BodyAsAvatar(user);
            foreach (int j in new[] { 9, 13, 14, 10, 11 }) rest.SetMissing(j);
            HumanoidRetarget r = Create(rest);
            BodyPose pose = RandomPose(rng, user);
            var bones = new Quat[N];
            r.Apply(pose, user, RetargetMode.ScaleAvatarToUser, bones, out _, out _);
            foreach (int j in new[] { 0, 1, 2, 3, 4, 5, 7, 8, 12, 15, 16, 17, 18, 19, 20, 21 })
                Assert.Less(MathTestUtil.QuatDistance(pose.GlobalRotation(j), bones[j]), 2e-6f, "joint " + j);
            Assert.AreEqual(Quat.Identity, bones[9], "an absent bone gets identity");
        }

        [Test]
        public void TheRestPoseRoundTrips()
        {
            // Any bone axes, avatar in the body model's T-pose: the body's rest pose gives the avatar's rest rotations.
            var rng = new Random(7);
            for (int trial = 0; trial < 10; trial++)
            {
                BodyShape user = RandomPoses.Shape(rng);
                AvatarRestPose rest = BodyAsAvatar(RandomPoses.Shape(rng), rng);
                if (trial % 2 == 1) foreach (int j in new[] { 6, 12, 13, 10 }) rest.SetMissing(j);
                HumanoidRetarget r = Create(rest);
                BodyPose pose = BodyPose.Rest(user, new Vec3(0f, -MathF.Min(user.RestPosition(10).y, user.RestPosition(11).y), 0f));
                var bones = new Quat[N];
                r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones, out Vec3 hips, out _);
                for (int j = 0; j < N; j++)
                    if (rest.Has(j)) Assert.Less(MathTestUtil.QuatDistance(rest.Rotation(j), bones[j]), 2e-6f, "joint " + j);
                Assert.Less(Vec3.Distance(rest.Position(0), hips), 1e-5f, "hips at their rest place: feet on the floor");
            }
        }

        [Test]
        public void AMissingRequiredBoneIsAClearError()
        {
            BodyShape user = BodyShape.Default;
            foreach (int j in new[] { 0, 1, 4, 7, 3, 15, 16, 18, 20, 21 })
            {
                AvatarRestPose rest = BodyAsAvatar(user);
                rest.SetMissing(j);
                Assert.IsFalse(HumanoidRetarget.TryCreate(rest, out HumanoidRetarget r, out string error));
                StringAssert.StartsWith($"the avatar has no {HumanoidMap.BoneName(j)} bone", error);
                Assert.AreEqual(0f, r.AvatarHeight);
            }
            Assert.IsFalse(HumanoidRetarget.TryCreate(new AvatarRestPose(), out _, out string none));
            StringAssert.Contains("no Hips bone", none);
        }

        [Test]
        public void DegenerateRestPosesAreRefused()
        {
            BodyShape user = BodyShape.Default;
            AvatarRestPose rest = BodyAsAvatar(user);
            rest.SetBone(4, rest.Position(1), Quat.Identity);
            Assert.IsFalse(HumanoidRetarget.TryCreate(rest, out _, out string error));
            StringAssert.Contains("LeftUpperLeg and LeftLowerLeg bones are at the same place", error);
            rest = BodyAsAvatar(user);
            rest.SetBone(5, new Vec3(float.NaN, 0f, 0f), Quat.Identity);
            Assert.IsFalse(HumanoidRetarget.TryCreate(rest, out _, out error));
            StringAssert.Contains("RightLowerLeg bone has a non-finite position", error);
            rest = BodyAsAvatar(user);
            for (int j = 0; j < N; j++) rest.SetBone(j, rest.Position(j) - new Vec3(0f, 2f, 0f), rest.Rotation(j));
            rest.SetMissing(10); rest.SetMissing(11);
            Assert.IsFalse(HumanoidRetarget.TryCreate(rest, out _, out error));
            StringAssert.Contains("does not stand upright on y = 0", error);
        }

        [Test]
        public void WithoutToesTheFloorIsTheAvatarRoot()
        {
            BodyShape user = BodyShape.Default;
            AvatarRestPose rest = BodyAsAvatar(user);
            rest.SetMissing(10); rest.SetMissing(11);
            HumanoidRetarget r = Create(rest);
            Assert.AreEqual(rest.Position(15).y + BodyShape.HeightMargin, r.AvatarHeight, 1e-6f);
            Assert.AreEqual(rest.Position(0).y, r.HipsHeight, 1e-6f);
        }

        [Test]
        public void ApplyAllocatesNothingAndSurvivesShortSpans()
        {
            BodyShape user = BodyShape.Default;
            HumanoidRetarget r = Create(APoseAvatar(new Random(8)));
            BodyPose pose = RandomPose(new Random(9), user);
            var bones = new Quat[N];
            float sink = 0f;
            AllocationMeter.AssertNoAllocation(200, i =>
            {
                r.Apply(pose, user, (RetargetMode)(i % 2), bones, out Vec3 hips, out float s);
                sink += hips.y + s;
            }, "HumanoidRetarget.Apply");
            r.Apply(pose, user, RetargetMode.ScaleAvatarToUser, new Quat[3], out _, out _);
            r.Apply(pose, user, RetargetMode.ScaleAvatarToUser, Span<Quat>.Empty, out Vec3 h, out _);
            Assert.IsTrue(h.IsFinite && float.IsFinite(sink));
            // An invalid user shape falls back to the default body rather than producing NaN.
            r.Apply(pose, new BodyShape(), RetargetMode.ScaleAvatarToUser, bones, out h, out float scale);
            Assert.IsTrue(h.IsFinite && float.IsFinite(scale) && scale > 0f);
        }
    }
}
