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

        /// <summary>
        /// A random user's random pose retargeted onto the body model's rest at <paramref name="k"/> times the user's
        /// size (random bone axes) and placed; <paramref name="joints"/> are the avatar's joints in the tracking
        /// space, as Unity's hierarchy puts them once the driver has set the root's scale, the hips' position and
        /// the bones' rotations.
        /// </summary>
        static AvatarPlacement RetargetAndPlace(Random rng, float k, RetargetMode mode, out BodyPose pose, out Vec3[] joints)
        {
            BodyShape user = RandomPoses.Shape(rng);
            AvatarRestPose rest = HumanoidRetargetTests.BodyAsAvatar(user, rng, k);
            HumanoidRetarget r = HumanoidRetargetTests.Create(rest);
            pose = HumanoidRetargetTests.RandomPose(rng, user);
            var bones = new Quat[N];
            r.Apply(pose, user, mode, bones, out Vec3 hips, out float scale);
            Assert.IsTrue(AvatarPlacement.TryPlace(hips, scale, out AvatarPlacement place));
            Vec3[] q = HumanoidRetargetTests.AvatarFk(rest, bones, hips);
            joints = new Vec3[N];
            for (int j = 0; j < N; j++) joints[j] = place.hipsPosition + (q[j] - q[0]) * place.rootScale;
            return place;
        }

        [Test]
        public void AnAvatarOfAnySizeScaledToTheUserStandsOnTheUsersJoints()
        {
            var rng = new Random(11);
            foreach (float k in new[] { 0.5f, 0.8f, 1f, 1.3f, 2f })
            {
                AvatarPlacement place = RetargetAndPlace(rng, k, RetargetMode.ScaleAvatarToUser, out BodyPose pose, out Vec3[] joints);
                Assert.AreEqual(1f / k, place.rootScale, 1e-5f, "the root is scaled by the user's size over the avatar's");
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
                AvatarPlacement place = RetargetAndPlace(rng, k, RetargetMode.KeepAvatarProportions, out BodyPose pose, out Vec3[] joints);
                Assert.AreEqual(1f, place.rootScale);
                Vec3 pelvis = pose.Position(0);
                // Every joint k times the body's from the pelvis, the hips k times the pelvis's height: the feet on
                // the floor wherever the user's are, the avatar over the user's pelvis.
                Assert.Less(Vec3.Distance(place.hipsPosition, new Vec3(pelvis.x, k * pelvis.y, pelvis.z)), 1e-5f, "k " + k);
                Assert.Less(Vec3.Distance(place.rootPosition, new Vec3(pelvis.x, 0f, pelvis.z)), 1e-5f);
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
