using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// The seam between the retargeting and the humanoid driver, without the engine: the retargeting's root-space
    /// results, placed by <see cref="AvatarPlacement"/> and scaled as the driver scales the root, put an avatar of
    /// any size on the user's joints in the tracking space. The avatar's joints come from its own hierarchy
    /// (<see cref="HumanoidRetargetTests.AvatarFk"/>: rest offsets turned by the bones' rotations), not from the pose.
    /// </summary>
    public class AvatarPlacementTests
    {
        const int N = Skeleton.JointCount;

        /// <summary>The avatar's joints in the tracking space, as Unity's hierarchy puts them once the driver has set
        /// the root's scale, the hips' position and the bones' rotations.</summary>
        static Vec3[] PlacedJoints(in AvatarRestPose rest, Quat[] bones, Vec3 rootSpaceHips, in AvatarPlacement place)
        {
            Vec3[] q = HumanoidRetargetTests.AvatarFk(rest, bones, rootSpaceHips);
            var world = new Vec3[N];
            for (int j = 0; j < N; j++) world[j] = place.hipsPosition + (q[j] - q[0]) * place.rootScale;
            return world;
        }

        [Test]
        public void AnAvatarOfAnySizeScaledToTheUserStandsOnTheUsersJoints()
        {
            var rng = new Random(11);
            foreach (float k in new[] { 0.5f, 0.8f, 1f, 1.3f, 2f })
            {
                BodyShape user = RandomPoses.Shape(rng);
                AvatarRestPose rest = HumanoidRetargetTests.BodyAsAvatar(user, rng, k);
                HumanoidRetarget r = HumanoidRetargetTests.Create(rest);
                BodyPose pose = HumanoidRetargetTests.RandomPose(rng, user);
                var bones = new Quat[N];
                r.Apply(pose, user, RetargetMode.ScaleAvatarToUser, bones, out Vec3 hips, out float scale);
                Assert.IsTrue(AvatarPlacement.TryPlace(hips, scale, out AvatarPlacement place));
                Assert.AreEqual(1f / k, place.rootScale, 1e-5f, "the root is scaled by the user's size over the avatar's");
                Vec3[] joints = PlacedJoints(rest, bones, hips, place);
                for (int j = 0; j < N; j++)
                    Assert.Less(Vec3.Distance(joints[j], pose.Position(j)), 1e-5f, "k " + k + " joint " + j);
                Vec3 pelvis = pose.Position(0);
                Assert.Less(Vec3.Distance(place.rootPosition, new Vec3(pelvis.x, 0f, pelvis.z)), 1e-5f, "the root on the floor under the pelvis");
            }
        }

        [Test]
        public void AnAvatarKeepingItsProportionsStandsOnTheFloorUnderTheUsersPelvis()
        {
            var rng = new Random(12);
            foreach (float k in new[] { 0.5f, 1.3f, 2f })
            {
                BodyShape user = RandomPoses.Shape(rng);
                AvatarRestPose rest = HumanoidRetargetTests.BodyAsAvatar(user, rng, k);
                HumanoidRetarget r = HumanoidRetargetTests.Create(rest);
                BodyPose pose = HumanoidRetargetTests.RandomPose(rng, user);
                var bones = new Quat[N];
                r.Apply(pose, user, RetargetMode.KeepAvatarProportions, bones, out Vec3 hips, out float scale);
                Assert.IsTrue(AvatarPlacement.TryPlace(hips, scale, out AvatarPlacement place));
                Assert.AreEqual(1f, place.rootScale);
                Vec3 pelvis = pose.Position(0);
                // Every joint k times the body's from the pelvis, the hips k times the pelvis's height: the feet on
                // the floor wherever the user's are, the avatar over the user's pelvis.
                Assert.Less(Vec3.Distance(place.hipsPosition, new Vec3(pelvis.x, k * pelvis.y, pelvis.z)), 1e-5f, "k " + k);
                Assert.Less(Vec3.Distance(place.rootPosition, new Vec3(pelvis.x, 0f, pelvis.z)), 1e-5f);
                Vec3[] joints = PlacedJoints(rest, bones, hips, place);
                for (int j = 0; j < N; j++)
                    Assert.Less(Vec3.Distance(joints[j] - place.hipsPosition, (pose.Position(j) - pelvis) * k), 1e-5f, "k " + k + " joint " + j);
            }
        }

        [Test]
        public void NonFiniteHipsPlaceNothingAndABadScaleCountsAsOne()
        {
            Assert.IsFalse(AvatarPlacement.TryPlace(new Vec3(float.NaN, 1f, 0f), 1f, out _));
            Assert.IsFalse(AvatarPlacement.TryPlace(new Vec3(0f, float.PositiveInfinity, 0f), 1f, out _));
            Assert.IsFalse(AvatarPlacement.TryPlace(new Vec3(3e38f, 1f, 0f), 10f, out _), "overflow once scaled");
            foreach (float bad in new[] { 0f, -2f, float.NaN, float.PositiveInfinity })
            {
                Assert.IsTrue(AvatarPlacement.TryPlace(new Vec3(0.5f, 0.9f, -1f), bad, out AvatarPlacement p));
                Assert.AreEqual(1f, p.rootScale);
                Assert.AreEqual(new Vec3(0.5f, 0.9f, -1f), p.hipsPosition);
                Assert.AreEqual(new Vec3(0.5f, 0f, -1f), p.rootPosition);
            }
        }

        [Test]
        public void TryPlaceAllocatesNothing()
        {
            float sink = 0f;
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                AvatarPlacement.TryPlace(new Vec3(i, 0.9f, 0f), 1f + i % 3, out AvatarPlacement p);
                sink += p.hipsPosition.y;
            }, "AvatarPlacement.TryPlace");
            Assert.IsTrue(float.IsFinite(sink));
        }
    }
}
