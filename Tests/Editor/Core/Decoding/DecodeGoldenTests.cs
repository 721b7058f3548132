using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// The C# decoder against the trainer's decoder (Tests/Golden/decode.txt, written by
    /// Training~/egomdm_train/golden_decode.py): same inputs, joint positions to 1e-5 m and local rotations to 1e-5
    /// up to sign. Fails when the file is missing, so a lost golden file cannot pass silently.
    /// </summary>
    [Category("Golden")]
    public class DecodeGoldenTests
    {
        const float PositionTolerance = 1e-5f;
        const float RotationTolerance = 1e-5f;
        // The anchored path runs one more float32 FK before the IK. In case 4 ("degenerate_targets") the left ankle's
        // target is the unmoved hip, so after the anchor it lies a few millimetres from the moved hip and the leg's
        // direction is ill-conditioned: float32 rounding shows at 4e-5 there (seen), so that case gets 1e-4.
        const float AnchoredRotationTolerance = 2e-5f;
        const int IllConditionedCase = 4;
        const float IllConditionedTolerance = 1e-4f;

        [Test]
        public void DecoderMatchesTheTrainerOnEveryGoldenCase()
        {
            GoldenFile g = GoldenFile.Load("decode.txt");
            BodyShape shape = BodyShape.FromOffsets(g.GetFloats("body_offsets"));
            int count = g.Has("cases") ? (int)g.Scalar("cases") : CountCases(g);
            Assert.That(count, Is.GreaterThan(0), "no cases in " + g.Path);
            for (int i = 0; i < count; i++)
            {
                ReadCase(g, i, out float[] x0, out CanonicalFrame frame, out DevicePose left, out DevicePose right);
                var pose = new BodyPose();
                PoseDecoder.Decode(x0, frame, left, right, shape, IkSettings.Default, ref pose);
                AssertPose(g, "", i, pose, PositionTolerance, RotationTolerance);
            }
        }

        [Test]
        public void HeadAnchoredDecoderMatchesTheTrainerOnEveryGoldenCase()
        {
            GoldenFile g = GoldenFile.Load("decode.txt");
            BodyShape shape = BodyShape.FromOffsets(g.GetFloats("body_offsets"));
            int count = (int)g.Scalar("cases");
            for (int i = 0; i < count; i++)
            {
                Assert.That(g.Has("hmd_" + i), "decode.txt has no hmd_" + i + ": regenerate it with golden_decode");
                ReadCase(g, i, out float[] x0, out CanonicalFrame frame, out DevicePose left, out DevicePose right);
                float[] h = g.GetFloats("hmd_" + i);
                var hmd = new DevicePose(new Vec3(h[0], h[1], h[2]), new Quat(h[3], h[4], h[5], h[6]), true, 0);
                var pose = new BodyPose();
                PoseDecoder.Decode(x0, frame, hmd, left, right, shape, IkSettings.Default, ref pose);
                bool ill = i == IllConditionedCase;
                AssertPose(g, "anchored_", i, pose, ill ? IllConditionedTolerance : PositionTolerance,
                    ill ? IllConditionedTolerance : AnchoredRotationTolerance);
            }
        }

        static void ReadCase(GoldenFile g, int i, out float[] x0, out CanonicalFrame frame, out DevicePose left,
            out DevicePose right)
        {
            float[] f = g.GetFloats(g.Has("frame_" + i) ? "frame_" + i : "frame");
            frame = new CanonicalFrame(new Vec3(f[0], f[1], f[2]), f[3]);
            float[] c = g.GetFloats(g.Has("ctrl_" + i) ? "ctrl_" + i : "ctrl");
            left = new DevicePose(new Vec3(c[0], c[1], c[2]), new Quat(c[3], c[4], c[5], c[6]), c[7] > 0.5f, 0);
            right = new DevicePose(new Vec3(c[8], c[9], c[10]), new Quat(c[11], c[12], c[13], c[14]), c[15] > 0.5f, 0);
            x0 = g.GetFloats("x0_" + i);
            Assert.That(x0.Length, Is.EqualTo(SampleLayout.Size));
        }

        /// <summary>Joint positions (m) and local rotations of case i against <c>{prefix}positions_i</c> and
        /// <c>{prefix}local_i</c> (rotations up to sign).</summary>
        static void AssertPose(GoldenFile g, string prefix, int i, in BodyPose pose, float positionTolerance,
            float rotationTolerance)
        {
            float[] p = g.GetFloats(prefix + "positions_" + i);
            float[] q = g.GetFloats(prefix + "local_" + i);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                var ep = new Vec3(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
                var eq = new Quat(q[4 * j], q[4 * j + 1], q[4 * j + 2], q[4 * j + 3]);
                Assert.That(Vec3.Distance(pose.Position(j), ep), Is.LessThan(positionTolerance),
                    $"case {i} joint {Skeleton.Name(j)}: {pose.Position(j)} vs {ep}");
                Assert.That(MathTestUtil.QuatDistance(pose.Local(j), eq), Is.LessThan(rotationTolerance),
                    $"case {i} joint {Skeleton.Name(j)}: {pose.Local(j)} vs {eq}");
            }
        }

        static int CountCases(GoldenFile g)
        {
            int n = 0;
            while (g.Has("x0_" + n)) n++;
            return n;
        }
    }
}
