using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>The humanoid driver on the mannequin, in play mode: errors, world placement, allocation.</summary>
    public class HumanoidDriverTests
    {
        GameObject _root;

        [SetUp]
        public void SetUp() => _root = new GameObject("HumanoidDriverTests");

        [TearDown]
        public void TearDown() => Object.DestroyImmediate(_root);

        [Test]
        public void ANullAnimatorIsRefusedWithAClearError()
        {
            Assert.IsFalse(HumanoidDriver.TryCreate(null, out HumanoidDriver driver, out string error));
            Assert.IsNull(driver);
            StringAssert.Contains("no Animator", error);
        }

        [Test]
        public void AnAnimatorWithoutAHumanoidAvatarIsRefusedWithAClearError()
        {
            var animator = _root.AddComponent<Animator>();
            Assert.IsFalse(HumanoidDriver.TryCreate(animator, out HumanoidDriver driver, out string error));
            Assert.IsNull(driver);
            StringAssert.Contains("no valid humanoid Avatar", error);
        }

        [Test]
        public void AHumanoidThatLostARequiredBoneIsRefusedNamingTheBone()
        {
            Animator mannequin = Mannequin.Build(_root.transform, BodyShape.Default);
            Object.DestroyImmediate(mannequin.GetBoneTransform(HumanBodyBones.LeftLowerArm).gameObject);
            Assert.IsFalse(HumanoidDriver.TryCreate(mannequin, out HumanoidDriver driver, out string error));
            Assert.IsNull(driver);
            StringAssert.Contains("LeftLowerArm", error);
            StringAssert.Contains("LeftHand", error, "the hand went with its parent");
        }

        [Test]
        public void TheRestPoseLandsOnTheJointsInTheTrackingSpacesWorldPlace()
        {
            BodyShape shape = BodyShape.Default;
            Animator mannequin = Mannequin.Build(_root.transform, shape);
            HumanoidDriver driver = Drive(mannequin);
            using (driver)
            {
                Transform space = TrackingSpace(new Vector3(1f, 0.2f, -2f), 30f);
                BodyPose pose = BodyPose.Rest(shape, new Vec3(0.3f, shape.RestPosition(0).y - LowestRestY(shape), 0.5f));
                foreach (RetargetMode mode in new[] { RetargetMode.ScaleAvatarToUser, RetargetMode.KeepAvatarProportions })
                {
                    driver.mode = mode;
                    driver.Apply(pose, shape, space);
                    for (int j = 0; j < Skeleton.JointCount; j++)
                    {
                        Vector3 expected = space.TransformPoint(pose.Position(j).ToVector3());
                        Vector3 actual = mannequin.GetBoneTransform(HumanoidBones.Of(j)).position;
                        Assert.That((actual - expected).magnitude, Is.LessThan(1e-3f), mode + ": " + HumanoidMap.BoneName(j));
                    }
                }
            }
        }

        [Test]
        public void AnAvatarOfAnotherSizeOnAScaledRootIsScaledOntoTheUsersJoints()
        {
            // The avatar is 0.6 of the user's size in its own units and its root is scaled by 1.25: 0.75 of the user
            // as it stands in the scene, so scaling it to the user multiplies the root's scale by 1 / 0.75.
            BodyShape user = BodyShape.Default;
            Animator mannequin = Mannequin.Build(_root.transform, user.Scaled(0.6f));
            mannequin.transform.localScale = Vector3.one * 1.25f;
            HumanoidDriver driver = Drive(mannequin);
            using (driver)
            {
                Transform space = TrackingSpace(new Vector3(-0.5f, 0f, 1f), -60f);
                var local = new Quat[Skeleton.JointCount];
                for (int j = 0; j < local.Length; j++) local[j] = Quat.Identity;
                local[16] = Rotation.FromAxisAngle(Vec3.UnitZ, 0.7f);   // the left arm down
                local[19] = Rotation.FromAxisAngle(Vec3.UnitY, -0.9f);  // the right elbow bent
                local[4] = Rotation.FromAxisAngle(Vec3.UnitX, 0.5f);    // the left knee bent
                var pose = new BodyPose();
                pose.SetFromLocal(user, new Vec3(0.4f, -LowestRestY(user) - 0.05f, -0.3f), local);
                driver.mode = RetargetMode.ScaleAvatarToUser;
                driver.Apply(pose, user, space);
                Assert.That(mannequin.transform.localScale.y, Is.EqualTo(1.25f / 0.75f).Within(1e-3f), "the root's scale times the user's size over the avatar's");
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    Vector3 expected = space.TransformPoint(pose.Position(j).ToVector3());
                    Vector3 actual = mannequin.GetBoneTransform(HumanoidBones.Of(j)).position;
                    Assert.That((actual - expected).magnitude, Is.LessThan(1e-3f), HumanoidMap.BoneName(j));
                }
                Vector3 pelvis = space.TransformPoint(pose.Position(0).ToVector3());
                Vector3 root = mannequin.transform.position;
                // The space is turned about y only and stands at y = 0: its floor is the world's.
                Assert.That(new Vector3(root.x - pelvis.x, 0f, root.z - pelvis.z).magnitude, Is.LessThan(1e-4f), "the root under the hips");
                Assert.That(root.y, Is.EqualTo(0f).Within(1e-4f), "the root on the floor");
            }
        }

        [Test]
        public void ANonFinitePoseLeavesTheAvatarAsItWas()
        {
            BodyShape shape = BodyShape.Default;
            Animator mannequin = Mannequin.Build(_root.transform, shape);
            HumanoidDriver driver = Drive(mannequin);
            using (driver)
            {
                driver.Apply(BodyPose.Rest(shape, new Vec3(0f, 1f, 0f)), shape, null);
                Transform hand = mannequin.GetBoneTransform(HumanBodyBones.LeftHand);
                Vector3 before = hand.position;
                BodyPose broken = BodyPose.Rest(shape, new Vec3(float.NaN, 1f, 0f));
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    broken.SetPosition(j, new Vec3(float.NaN, float.NaN, float.NaN));
                    broken.SetGlobalRotation(j, new Quat(float.NaN, 0f, 0f, 1f));
                }
                Assert.DoesNotThrow(() => driver.Apply(broken, shape, null));
                Assert.AreEqual(before, hand.position);
            }
        }

        [Test]
        public void ApplyDoesNotAllocate()
        {
            BodyShape shape = BodyShape.Default;
            Animator mannequin = Mannequin.Build(_root.transform, shape);
            HumanoidDriver driver = Drive(mannequin);
            BodyPose pose = BodyPose.Rest(shape, new Vec3(0f, 1f, 0f));
            driver.Apply(pose, shape, _root.transform);
            var allocations = new GcAllocations();
            allocations.Measure(() =>
            {
                for (int i = 0; i < 100; i++) driver.Apply(pose, shape, _root.transform);
            });
            Assert.AreEqual(0, allocations.Count);
            driver.Dispose();
        }

        static HumanoidDriver Drive(Animator humanoid)
        {
            Assert.IsTrue(HumanoidDriver.TryCreate(humanoid, out HumanoidDriver driver, out string error), error);
            return driver;
        }

        Transform TrackingSpace(Vector3 position, float yawDegrees)
        {
            var space = new GameObject("Tracking Space").transform;
            space.SetParent(_root.transform, false);
            space.SetPositionAndRotation(position, Quaternion.Euler(0f, yawDegrees, 0f));
            return space;
        }

        static float LowestRestY(in BodyShape shape)
        {
            float lowest = 0f;
            for (int j = 0; j < Skeleton.JointCount; j++) lowest = Mathf.Min(lowest, shape.RestPosition(j).y);
            return lowest;
        }
    }
}
