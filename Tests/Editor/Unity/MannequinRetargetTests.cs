using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Unity
{
    /// <summary>
    /// The mannequin and the humanoid driver in edit mode: the mannequin is a valid Mecanim humanoid whose bones sit
    /// at the body model's rest joints, and retargeting the body model's rest pose onto it gives that rest pose back.
    /// </summary>
    public class MannequinRetargetTests
    {
        GameObject _root;

        [SetUp]
        public void SetUp() => _root = new GameObject("MannequinRetargetTests");

        [TearDown]
        public void TearDown() => Object.DestroyImmediate(_root);

        static BodyShape Tall => BodyShape.Default.Scaled(1.9f / BodyShape.Default.Height);

        [Test]
        public void TheMannequinIsAHumanoidWithEveryJointsBoneAtItsRestPosition()
        {
            BodyShape shape = Tall;
            Animator animator = Mannequin.Build(_root.transform, shape);
            Assert.IsTrue(animator.isHuman);
            Assert.IsTrue(animator.avatar.isValid);
            Transform hips = animator.GetBoneTransform(HumanBodyBones.Hips);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                Transform bone = animator.GetBoneTransform(HumanoidBones.Of(j));
                Assert.IsNotNull(bone, HumanoidMap.BoneName(j));
                Vector3 fromHips = bone.position - hips.position;
                Assert.That((fromHips - shape.RestPosition(j).ToVector3()).magnitude, Is.LessThan(1e-5f), HumanoidMap.BoneName(j));
            }
            float lowest = float.MaxValue;
            for (int j = 0; j < Skeleton.JointCount; j++)
                lowest = Mathf.Min(lowest, animator.GetBoneTransform(HumanoidBones.Of(j)).position.y);
            Assert.That(lowest - _root.transform.position.y, Is.EqualTo(0f).Within(1e-5f), "the lowest joint stands on the floor");
        }

        [Test]
        public void TheOptionalBonesAreTheOnesMecanimDoesNotRequire()
        {
            for (int j = 0; j < Skeleton.JointCount; j++)
                Assert.AreEqual(!HumanTrait.RequiredBone((int)HumanoidBones.Of(j)), HumanoidBones.IsOptional(j), HumanoidMap.BoneName(j));
        }

        [Test]
        public void AnInvalidShapeIsRefusedWithAClearError()
        {
            BodyShape broken = BodyShape.Default;
            broken[4] = new Vec3(float.NaN, 0f, 0f);
            var e = Assert.Throws<System.ArgumentException>(() => Mannequin.Build(_root.transform, broken));
            StringAssert.Contains("not valid", e.Message);
        }

        [TestCase(RetargetMode.ScaleAvatarToUser)]
        [TestCase(RetargetMode.KeepAvatarProportions)]
        public void RetargetingTheRestPoseOntoTheMannequinRoundTripsIt(RetargetMode mode)
        {
            BodyShape shape = Tall;
            Animator animator = Mannequin.Build(_root.transform, shape);
            Assert.IsTrue(HumanoidDriver.TryCreate(animator, out HumanoidDriver driver, out string error), error);
            using (driver)
            {
                float headAboveFloor = shape.RestPosition((int)Joint.Head).y - LowestRestY(shape);
                Assert.That(driver.avatarHeight, Is.InRange(headAboveFloor, headAboveFloor + 0.25f), "the avatar's height: its head joint's above the floor, or the crown's");
                driver.mode = mode;
                float standing = -LowestRestY(shape);
                BodyPose rest = BodyPose.Rest(shape, new Vec3(0.2f, standing, -0.4f));
                driver.Apply(rest, shape, null);
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    Transform bone = animator.GetBoneTransform(HumanoidBones.Of(j));
                    Assert.That((bone.position - rest.Position(j).ToVector3()).magnitude, Is.LessThan(1e-3f), "position of " + HumanoidMap.BoneName(j));
                    Assert.That(Quaternion.Angle(bone.rotation, Quaternion.identity), Is.LessThan(0.1f), "rotation of " + HumanoidMap.BoneName(j));
                }
                Assert.That(animator.transform.localScale.x, Is.EqualTo(1f).Within(1e-4f), "an avatar of the user's size is not scaled");
            }
        }

        [Test]
        public void AHumanoidWithoutTheOptionalBonesIsDrivenThroughTheBonesItHas()
        {
            BodyShape shape = BodyShape.Default;
            Animator animator = Mannequin.Build(_root.transform, shape);
            animator.avatar = WithoutOptionalBones(animator);
            Assert.IsTrue(animator.isHuman, "Mecanim accepts a humanoid without the optional bones");
            Assert.IsNull(animator.GetBoneTransform(HumanBodyBones.UpperChest));
            Assert.IsTrue(HumanoidDriver.TryCreate(animator, out HumanoidDriver driver, out string error), error);
            using (driver)
            {
                BodyPose rest = BodyPose.Rest(shape, new Vec3(0f, -LowestRestY(shape), 0f));
                Assert.DoesNotThrow(() => driver.Apply(rest, shape, null));
                foreach (HumanBodyBones b in new[] { HumanBodyBones.Head, HumanBodyBones.LeftHand, HumanBodyBones.RightFoot })
                    Assert.IsFalse(float.IsNaN(animator.GetBoneTransform(b).position.x), b.ToString());
            }
        }

        // The mannequin's hierarchy described again with UpperChest, Chest, Neck, the shoulders and the toes unmapped.
        static Avatar WithoutOptionalBones(Animator animator)
        {
            HumanDescription full = animator.avatar.humanDescription;
            var kept = new System.Collections.Generic.List<HumanBone>();
            foreach (HumanBone bone in full.human)
            {
                bool optional = false;
                for (int j = 0; j < Skeleton.JointCount; j++)
                    if (HumanoidBones.IsOptional(j) && bone.humanName == HumanTrait.BoneName[(int)HumanoidBones.Of(j)]) optional = true;
                if (!optional) kept.Add(bone);
            }
            full.human = kept.ToArray();
            return AvatarBuilder.BuildHumanAvatar(animator.gameObject, full);
        }

        static float LowestRestY(in BodyShape shape)
        {
            float lowest = 0f;
            for (int j = 0; j < Skeleton.JointCount; j++) lowest = Mathf.Min(lowest, shape.RestPosition(j).y);
            return lowest;
        }
    }
}
