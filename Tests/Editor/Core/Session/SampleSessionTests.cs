using System;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// The bundled demo sessions (Samples~/HeadlessDemo/Sessions, written by egomdm_train.make_sessions) read
    /// cleanly and their ground truth is consistent with this package's own forward kinematics and devices.
    /// </summary>
    public class SampleSessionTests
    {
        static string[] SessionFiles()
        {
            string root = Path.GetFullPath(Path.Combine(GoldenFile.Directory, "..", ".."));
            string dir = Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions");
            if (!Directory.Exists(dir)) Assert.Fail("no sample sessions at " + dir);
            string[] files = Directory.GetFiles(dir, "*" + SessionFormat.FileExtension);
            Array.Sort(files, StringComparer.Ordinal);
            if (files.Length == 0) Assert.Fail("no sample sessions at " + dir);
            return files;
        }

        [Test]
        public void SampleSessionsAreCleanShortAndSelfConsistent()
        {
            double total = 0;
            Span<Vec3> gp = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> gr = stackalloc Quat[Skeleton.JointCount];
            foreach (string path in SessionFiles())
            {
                SessionReadResult r = SessionReader.ReadFile(path);
                string name = Path.GetFileName(path);
                Assert.IsTrue(r.IsClean, name + ": " + string.Join("; ", r.Damage));
                Session s = r.Session;
                Assert.AreEqual(3, s.metadata.devices.Count, name);
                Assert.IsNotNull(s.metadata.restOffsets, name);
                Assert.IsNotNull(s.metadata.GetTag("clip"), name);
                Assert.IsTrue(s.HasGroundTruth, name);
                BodyShape shape = BodyShape.FromOffsets(s.metadata.restOffsets);
                Assert.IsTrue(shape.IsValid, name);
                Assert.AreEqual(shape.Height, s.metadata.userHeight, 1e-4, name + ": height per body-model.md");
                DevicePose[] head = s.SamplesOf(0);
                Assert.AreEqual(s.FrameCount, head.Length, name + ": one HMD sample per 60 Hz frame");
                double worst = 0;
                for (int f = 0; f < s.FrameCount; f++)
                {
                    ForwardKinematics.Compute(shape, s.rootPositions[f], Quat.Identity, s.LocalRotationsOf(f), gp, gr);
                    ReadOnlySpan<Vec3> joints = s.JointPositionsOf(f);
                    for (int j = 0; j < Skeleton.JointCount; j++) worst = Math.Max(worst, Vec3.Distance(gp[j], joints[j]));
                    // The HMD sits at the eyes: a few centimetres from the head joint.
                    Assert.Less(Vec3.Distance(head[f].position, joints[(int)Joint.Head]), 0.2, name + " frame " + f);
                    Assert.AreEqual(f / 60.0, s.frameTimes[f], 1e-9);
                }
                Assert.Less(worst, 1e-4, name + ": C# FK reproduces the recorded joints");
                total += s.FrameCount / 60.0;
            }
            Assert.LessOrEqual(total, 20.0 + 1e-9, "the samples stay small: at most 20 s in total");
        }
    }
}
