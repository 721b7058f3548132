using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class SkeletonTests
    {
        [Test]
        public void ParentsPrecedeChildrenAndMainChildrenAreChildren()
        {
            Assert.That(Skeleton.Parent(0), Is.EqualTo(-1));
            for (int j = 1; j < Skeleton.JointCount; j++)
                Assert.That(Skeleton.Parent(j), Is.InRange(0, j - 1), Skeleton.Name(j));
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                int c = Skeleton.MainChild(j);
                if (c < 0) { Assert.That(Skeleton.RestDirection(j), Is.EqualTo(Vec3.Zero)); continue; }
                Assert.That(Skeleton.Parent(c), Is.EqualTo(j), Skeleton.Name(j));
                Assert.That(Skeleton.RestDirection(j).Length, Is.EqualTo(1f));
                Assert.That(Skeleton.FrameHint(j).Length, Is.EqualTo(1f));
                Assert.That(Vec3.Dot(Skeleton.RestDirection(j), Skeleton.FrameHint(j)), Is.EqualTo(0f));
            }
        }

        [Test]
        public void TableRowsMatchTheContract()
        {
            // Spot checks copied from body-model.md's table, one per kind of row.
            Assert.That(Skeleton.Name(13), Is.EqualTo("L_collar"));
            Assert.That(Skeleton.Parent((int)Joint.LeftCollar), Is.EqualTo((int)Joint.Spine3));
            Assert.That(Skeleton.MainChild((int)Joint.LeftAnkle), Is.EqualTo((int)Joint.LeftFoot));
            Assert.That(Skeleton.RestDirection((int)Joint.LeftAnkle), Is.EqualTo(Vec3.UnitZ));
            Assert.That(Skeleton.FrameHint((int)Joint.RightAnkle), Is.EqualTo(Vec3.UnitY));
            Assert.That(Skeleton.RestDirection((int)Joint.RightElbow), Is.EqualTo(Vec3.UnitX));
            Assert.That(Skeleton.RestDirection((int)Joint.LeftShoulder), Is.EqualTo(-Vec3.UnitX));
            Assert.That(Skeleton.RestDirection((int)Joint.LeftHip), Is.EqualTo(-Vec3.UnitY));
            Assert.That(Skeleton.IsMainChild((int)Joint.LeftHip), Is.False);
            Assert.That(Skeleton.IsMainChild((int)Joint.Spine1), Is.True);
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.That(Skeleton.IndexOf(Skeleton.Name(j)), Is.EqualTo(j));
            Assert.That(Skeleton.IndexOf("tail"), Is.EqualTo(-1));
        }

        [Test]
        public void MetricGroupsPartitionTheJoints()
        {
            Assert.That(Skeleton.UpperBody.Length, Is.EqualTo(14));
            Assert.That(Skeleton.LowerBody.Length, Is.EqualTo(8));
            var seen = new HashSet<int>();
            foreach (int j in Skeleton.UpperBody) Assert.That(seen.Add(j), Is.True);
            foreach (int j in Skeleton.LowerBody) Assert.That(seen.Add(j), Is.True);
            Assert.That(seen.Count, Is.EqualTo(22));
            Assert.That(Skeleton.Hands.ToArray(), Is.EqualTo(new[] { 20, 21 }));
            Assert.That(Skeleton.Root.ToArray(), Is.EqualTo(new[] { 0 }));
        }

        [Test]
        public void LimbsAreParentMidChildChains()
        {
            int[] expected = { 16, 18, 20, 17, 19, 21, 1, 4, 7, 2, 5, 8 };
            for (int l = 0; l < Skeleton.LimbCount; l++)
            {
                var limb = (Limb)l;
                Assert.That(new[] { Skeleton.LimbParent(limb), Skeleton.LimbMid(limb), Skeleton.LimbChild(limb) },
                    Is.EqualTo(new[] { expected[3 * l], expected[3 * l + 1], expected[3 * l + 2] }));
                Assert.That(Skeleton.MainChild(Skeleton.LimbParent(limb)), Is.EqualTo(Skeleton.LimbMid(limb)));
                Assert.That(Skeleton.MainChild(Skeleton.LimbMid(limb)), Is.EqualTo(Skeleton.LimbChild(limb)));
            }
        }

        [Test]
        public void HumanoidMapNamesEveryJointOnce()
        {
            var names = new HashSet<string>();
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.That(names.Add(HumanoidMap.BoneName(j)), Is.True);
            Assert.That(HumanoidMap.BoneName(Joint.Spine3), Is.EqualTo("UpperChest"));
            Assert.That(HumanoidMap.BoneName(Joint.RightFoot), Is.EqualTo("RightToes"));
            Assert.That(HumanoidMap.BoneName(22), Is.Null);
        }
    }
}
