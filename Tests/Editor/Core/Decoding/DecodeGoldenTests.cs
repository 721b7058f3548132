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

        [Test]
        public void DecoderMatchesTheTrainerOnEveryGoldenCase()
        {
            GoldenFile g = GoldenFile.Load("decode.txt");
            BodyShape shape = BodyShape.FromOffsets(g.GetFloats("body_offsets"));
            int count = g.Has("cases") ? (int)g.Scalar("cases") : CountCases(g);
            Assert.That(count, Is.GreaterThan(0), "no cases in " + g.Path);
            IkSettings ik = IkSettings.Default;
            for (int i = 0; i < count; i++)
            {
                float[] f = g.GetFloats(g.Has("frame_" + i) ? "frame_" + i : "frame");
                var frame = new CanonicalFrame(new Vec3(f[0], f[1], f[2]), f[3]);
                float[] c = g.GetFloats(g.Has("ctrl_" + i) ? "ctrl_" + i : "ctrl");
                var left = new DevicePose(new Vec3(c[0], c[1], c[2]), new Quat(c[3], c[4], c[5], c[6]), c[7] > 0.5f, 0);
                var right = new DevicePose(new Vec3(c[8], c[9], c[10]), new Quat(c[11], c[12], c[13], c[14]), c[15] > 0.5f, 0);
                float[] x0 = g.GetFloats("x0_" + i);
                Assert.That(x0.Length, Is.EqualTo(SampleLayout.Size));
                var pose = new BodyPose();
                PoseDecoder.Decode(x0, frame, left, right, shape, ik, ref pose);
                float[] p = g.GetFloats("positions_" + i);
                float[] q = g.GetFloats("local_" + i);
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    var ep = new Vec3(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
                    var eq = new Quat(q[4 * j], q[4 * j + 1], q[4 * j + 2], q[4 * j + 3]);
                    Assert.That(Vec3.Distance(pose.Position(j), ep), Is.LessThan(PositionTolerance),
                        $"case {i} joint {Skeleton.Name(j)}: {pose.Position(j)} vs {ep}");
                    Assert.That(MathTestUtil.QuatDistance(pose.Local(j), eq), Is.LessThan(RotationTolerance),
                        $"case {i} joint {Skeleton.Name(j)}: {pose.Local(j)} vs {eq}");
                }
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
