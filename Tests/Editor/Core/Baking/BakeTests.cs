using System;
using System.Globalization;
using System.IO;
using System.Threading;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class BakeTests
    {
        string _dir;

        [SetUp]
        public void SetUp()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-bake-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); }
            catch (IOException) { }
        }

        static BodyPose[] Poses(int n)
        {
            SessionReplay r = new SessionReplay(ReplayTestData.Walk(n / 60.0), ReplayTestData.Tracker(), 2);
            return r.Poses(new FrameRange(0, r.FrameCount));
        }

        [Test]
        public void BvhBakeWritesWhatBvhWriterWritesAndReportsProgress()
        {
            BodyPose[] poses = Poses(300);
            var expected = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
            BvhWriter.Write(expected, BodyShape.Default, poses, 60f);
            var actual = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
            var reports = new List<float>();
            BvhBake.Write(actual, BodyShape.Default, poses, 60f, default, reports.Add);
            Assert.AreEqual(expected.ToString(), actual.ToString());
            Assert.Greater(reports.Count, 3);
            for (int i = 1; i < reports.Count; i++) Assert.GreaterOrEqual(reports[i], reports[i - 1]);
            Assert.AreEqual(1f, reports[reports.Count - 1]);
            Assert.Less(reports[0], 0.5f);
        }

        [Test]
        public void ACancelledBvhBakeLeavesTheOldFileAndNoFragment()
        {
            BodyPose[] poses = Poses(300);
            string path = Path.Combine(_dir, "take.bvh");
            File.WriteAllText(path, "old");
            using (var cancel = new CancellationTokenSource())
            {
                Assert.Throws<OperationCanceledException>(() =>
                    BvhBake.WriteFile(path, BodyShape.Default, poses, 60f, cancel.Token, p => { if (p > 0.3f) cancel.Cancel(); }));
            }
            Assert.AreEqual("old", File.ReadAllText(path));
            Assert.AreEqual(1, Directory.GetFiles(_dir).Length, "no temporary file left");
            BvhBake.WriteFile(path, BodyShape.Default, poses, 60f);
            StringAssert.StartsWith("HIERARCHY", File.ReadAllText(path));
        }

        static AvatarRestPose BodyAsAvatar(in BodyShape shape)
        {
            var rest = new AvatarRestPose();
            float lift = -MathF.Min(shape.RestPosition(10).y, shape.RestPosition(11).y);
            for (int j = 0; j < Skeleton.JointCount; j++) rest.SetBone(j, shape.RestPosition(j) + new Vec3(0f, lift, 0f), Quat.Identity);
            return rest;
        }

        [Test]
        public void AHumanoidBakeIsTheRetargetingOfEveryFrame()
        {
            BodyPose[] poses = Poses(120);
            BodyShape shape = BodyShape.Default;
            Assert.IsTrue(HumanoidRetarget.TryCreate(BodyAsAvatar(shape), out HumanoidRetarget retarget, out string error), error);
            HumanoidClip clip = HumanoidBake.Bake(retarget, shape, RetargetMode.KeepAvatarProportions, poses, 60f);
            Assert.AreEqual(poses.Length, clip.FrameCount);
            var bones = new Quat[Skeleton.JointCount];
            for (int f = 0; f < poses.Length; f += 17)
            {
                retarget.Apply(poses[f], shape, RetargetMode.KeepAvatarProportions, bones, out Vec3 hips, out float scale);
                Assert.AreEqual(hips, clip.HipsPositions[f]);
                Assert.AreEqual(scale, clip.AvatarScales[f]);
                for (int j = 0; j < Skeleton.JointCount; j++) Assert.AreEqual(bones[j], clip.BoneRotations[f * Skeleton.JointCount + j]);
            }
            HumanoidClipKeys keys = HumanoidBake.ReduceKeys(clip, 0.001f, 0.5f);
            Assert.AreEqual(Skeleton.JointCount, keys.Bones.Length);
            Assert.LessOrEqual(keys.KeptKeys, keys.OriginalKeys);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                Quat[] curve = clip.BoneCurve(j);
                int[] k = keys.Bones[j];
                for (int f = 0; f < curve.Length; f++)
                {
                    int i = Array.BinarySearch(k, f);
                    if (i >= 0) continue;
                    int b = ~i, a = b - 1;
                    Quat rebuilt = Quat.Slerp(curve[k[a]], curve[k[b]], (float)(f - k[a]) / (k[b] - k[a]));
                    Assert.LessOrEqual(KeyframeReducer.AngleDegrees(rebuilt, curve[f]), 0.5f + 1e-3f, $"bone {j} frame {f}");
                }
            }
        }

        [Test]
        public void ACancelledHumanoidBakeThrows()
        {
            BodyPose[] poses = Poses(200);
            BodyShape shape = BodyShape.Default;
            Assert.IsTrue(HumanoidRetarget.TryCreate(BodyAsAvatar(shape), out HumanoidRetarget retarget, out _));
            using (var cancel = new CancellationTokenSource())
            {
                cancel.Cancel();
                Assert.Throws<OperationCanceledException>(() => HumanoidBake.Bake(retarget, shape, RetargetMode.KeepAvatarProportions, poses, 60f, cancel.Token));
            }
            Assert.Throws<ArgumentOutOfRangeException>(() => HumanoidBake.Bake(retarget, shape, RetargetMode.KeepAvatarProportions, poses, 0f));
        }
    }
}
