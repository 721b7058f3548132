using System;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>`egomdm grip`: the copied session's controllers moved by exactly the offset and turn, nothing else changed.</summary>
    [NonParallelizable]
    public class GripCommandTests
    {
        string _dir;

        [SetUp]
        public void Setup()
        {
            _dir = Path.Combine(Path.GetTempPath(), "egomdm-grip-" + Guid.NewGuid().ToString("N"));
            Directory.CreateDirectory(_dir);
        }

        [TearDown]
        public void TearDown()
        {
            try { Directory.Delete(_dir, true); } catch (IOException) { }
        }

        static Quat RandomRotation(Random rng)
        {
            double g() => Math.Sqrt(-2 * Math.Log(1 - rng.NextDouble())) * Math.Cos(2 * Math.PI * rng.NextDouble());
            return Quat.NormalizeSafe(new Quat((float)g(), (float)g(), (float)g(), (float)g()));
        }

        string WriteSession()
        {
            var rng = new Random(3);
            var session = new Session { metadata = SessionMetadata.ForHeadAndControllers(72f) };
            var samples = new System.Collections.Generic.List<DeviceSample>();
            for (int i = 0; i < 60; i++)
            {
                double t = i / 72.0;
                for (int d = 0; d < 3; d++)
                    samples.Add(new DeviceSample(d, new DevicePose(
                        new Vec3((float)rng.NextDouble(), 1f + (float)rng.NextDouble(), (float)rng.NextDouble()),
                        RandomRotation(rng), i % 10 != 7, t)));
            }
            session.samples = samples.ToArray();
            var times = new double[30]; var roots = new Vec3[30]; var joints = new Vec3[30 * 22]; var rots = new Quat[30 * 22];
            for (int f = 0; f < 30; f++)
            {
                times[f] = f / 60.0; roots[f] = new Vec3(0f, 0.9f, 0.01f * f);
                for (int j = 0; j < 22; j++) { joints[f * 22 + j] = new Vec3(j, f, 1f); rots[f * 22 + j] = Quat.Identity; }
            }
            session.SetGroundTruth(times, roots, joints, rots);
            string path = Path.Combine(_dir, "in", "s.egosession");
            Directory.CreateDirectory(Path.GetDirectoryName(path));
            SessionWriter.WriteFile(path, session);
            return path;
        }

        static int Run(out string stdout, out string stderr, params string[] args) => CliRunner.Run(out stdout, out stderr, args);

        [Test]
        public void ControllersMoveByExactlyTheOffsetAndTurn()
        {
            string input = WriteSession();
            string outDir = Path.Combine(_dir, "out");
            Assert.AreEqual(ExitCode.Ok, Run(out string o, out string e, "grip", input, "--out", outDir, "--offset=3,-2,1", "--turn", "20", "--axis", "1,0,0"), e);
            StringAssert.Contains("grip offset (3, -2, 1) cm, turn 20 deg", o);
            Session before = SessionReader.ReadFile(input).Session;
            Session after = SessionReader.ReadFile(Path.Combine(outDir, "s.egosession")).Session;
            Assert.AreEqual(before.samples.Length, after.samples.Length);
            var offset = new Vec3(0.03f, -0.02f, 0.01f);
            float half = 10f * MathF.PI / 180f;
            for (int i = 0; i < before.samples.Length; i++)
            {
                DevicePose a = before.samples[i].pose, b = after.samples[i].pose;
                int d = before.samples[i].device;
                Assert.AreEqual(d, after.samples[i].device);
                Assert.AreEqual(a.timestamp, b.timestamp);
                Assert.AreEqual(a.isTracked, b.isTracked);
                if (d == 0)
                {
                    Assert.AreEqual(a.position, b.position, "the head is copied unchanged");
                    Assert.AreEqual(a.rotation, b.rotation);
                    continue;
                }
                // Seen from the original controller: displaced by the offset (mirrored in x on the right) ...
                Vec3 expected = d == 1 ? offset : new Vec3(-offset.x, offset.y, offset.z);
                Vec3 local = Quat.Inverse(a.rotation) * (b.position - a.position);
                Assert.Less(Vec3.Distance(expected, local), 2e-6f, "sample " + i);
                Assert.AreEqual(offset.Length, Vec3.Distance(a.position, b.position), 2e-6f);
                // ... and turned by 20 degrees about its x axis (a rotation about x is its own mirror image in x).
                var turn = new Quat(MathF.Sin(half), 0f, 0f, MathF.Cos(half));
                Quat rel = Quat.Inverse(a.rotation) * b.rotation;
                Assert.AreEqual(1f, MathF.Abs(Quat.Dot(turn, rel)), 1e-5f, "turn of sample " + i);
            }
            Assert.AreEqual(before.jointPositions, after.jointPositions, "ground truth copied");
            Assert.AreEqual(before.frameTimes, after.frameTimes);
        }

        [Test]
        public void TheCorrectionUndoesTheDisplacement()
        {
            string input = WriteSession();
            string outDir = Path.Combine(_dir, "fixed");
            Assert.AreEqual(ExitCode.Ok, Run(out _, out string e, "grip", Path.GetDirectoryName(input), "--out", outDir, "--offset=-6,0,2", "--turn", "30", "--correct"), e);
            Session before = SessionReader.ReadFile(input).Session;
            Session after = SessionReader.ReadFile(Path.Combine(outDir, "s.egosession")).Session;
            for (int i = 0; i < before.samples.Length; i++)
            {
                Assert.Less(Vec3.Distance(before.samples[i].pose.position, after.samples[i].pose.position), 1e-5f);
                Assert.Greater(MathF.Abs(Quat.Dot(before.samples[i].pose.rotation, after.samples[i].pose.rotation)), 1f - 1e-6f);
            }
        }

        [Test]
        public void BadArgumentsAreUsageErrors()
        {
            string input = WriteSession();
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e, "grip", input));
            StringAssert.Contains("--out DIR is required", e);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out e, "grip", input, "--out", _dir, "--offset", "1,2"));
            StringAssert.Contains("--offset takes X,Y,Z", e);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out e, "grip", input, "--out", _dir, "--axis", "0,0,0", "--turn", "5"));
            StringAssert.Contains("--axis must not be zero", e);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out e, "grip", input, "--out", Path.GetDirectoryName(input)));
            StringAssert.Contains("would be overwritten", e);
            Assert.AreEqual(ExitCode.Ok, Run(out string help, out _, "grip", "--help"));
            StringAssert.StartsWith("usage: egomdm grip", help);
        }
    }
}
