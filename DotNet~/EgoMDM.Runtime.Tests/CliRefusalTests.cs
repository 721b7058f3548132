using System;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// What the `egomdm` verbs refuse, and how: corrupt time spans, a bad file in a batch, a model path that is a
    /// file, outputs that would overwrite an input. Each ends in a message that names the problem and a non-zero
    /// exit code, never a stack trace or a destroyed input.
    /// </summary>
    [NonParallelizable]
    public class CliRefusalTests : CliTestFolder
    {
        protected override string FolderPrefix => "egomdm-refusal-";

        /// <summary>
        /// A walking session written with the core's streaming <see cref="SessionWriter"/>: three devices at 60 Hz,
        /// optionally ground truth on the same times; <paramref name="headTime"/> may re-date a head sample.
        /// </summary>
        static string Craft(string path, int frames, bool withTruth, Func<int, double> headTime = null, Func<int, double> frameTime = null)
        {
            Directory.CreateDirectory(Path.GetDirectoryName(path));
            using var file = File.Create(path);
            using var writer = new SessionWriter(file, SessionMetadata.ForHeadAndControllers(60f));
            for (int i = 0; i < frames; i++)
            {
                double t = i / 60.0;
                var head = new Vec3(0.1f * (float)Math.Sin(t), 1.6f, 0.3f * (float)t);
                writer.AppendSample(0, new DevicePose(head, Quat.Identity, true, headTime != null ? headTime(i) : t));
                writer.AppendSample(1, new DevicePose(head + new Vec3(-0.3f, -0.5f, 0.2f), Quat.Identity, true, t));
                writer.AppendSample(2, new DevicePose(head + new Vec3(0.3f, -0.5f, 0.2f), Quat.Identity, true, t));
            }
            if (withTruth)
            {
                var joints = new Vec3[Skeleton.JointCount];
                var rotations = new Quat[Skeleton.JointCount];
                for (int f = 0; f < frames; f++)
                {
                    double t = f / 60.0;
                    var root = new Vec3(0.1f * (float)Math.Sin(t), 0.95f, 0.3f * (float)t);
                    BodyPose p = BodyPose.Rest(BodyShape.Default, root);
                    for (int j = 0; j < Skeleton.JointCount; j++) { joints[j] = p.Position(j); rotations[j] = Quat.Identity; }
                    writer.AppendFrame(frameTime != null ? frameTime(f) : t, root, joints, rotations);
                }
            }
            writer.Finish();
            return path;
        }

        static void AssertNoStackTrace(string stderr)
        {
            StringAssert.DoesNotContain("Exception", stderr);
            StringAssert.DoesNotContain("   at ", stderr);
        }

        // ---- time spans -------------------------------------------------------------------------------------------

        // A timestamp within the session format's bounds (|t| <= 1e7 s) but far from the others makes the session's
        // span absurd: the replay refuses it before allocating anything.
        [TestCase(1e5), TestCase(9.9e6), TestCase(-1e5)]
        public void ASessionWithOneExtremeHeadTimestampIsRefused(double stamp)
        {
            string session = Craft(PathOf($"extreme-{stamp:R}.egosession"), 30, withTruth: false, headTime: i => i == 12 ? stamp : i / 60.0);
            string bvh = PathOf($"extreme-{stamp:R}.bvh");
            int rc = Run(out _, out string e, "reconstruct", session, "--out", bvh, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Input, rc, e);
            StringAssert.Contains("head samples span", e);
            StringAssert.Contains("more than the 6 h a session may last", e);
            AssertNoStackTrace(e);
            Assert.IsFalse(File.Exists(bvh), "nothing written");
        }

        // Beyond the format's bounds the reader drops the sample as damage (session-format.md) and says so; the rest
        // of the session is reconstructed (exit 0), so one wild value costs one sample, not the recording.
        [TestCase(1e9), TestCase(1e300), TestCase(-1e300)]
        public void AHeadTimestampBeyondTheFormatBoundsIsDroppedAndTheRestReconstructed(double stamp)
        {
            string session = Craft(PathOf($"wild-{stamp:R}.egosession"), 30, withTruth: false, headTime: i => i == 12 ? stamp : i / 60.0);
            string bvh = PathOf($"wild-{stamp:R}.bvh");
            int rc = Run(out string o, out string e, "reconstruct", session, "--out", bvh, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            StringAssert.Contains("1 with a timestamp or position out of bounds dropped", e);
            AssertNoStackTrace(e);
            Assert.IsTrue(File.Exists(bvh));
            StringAssert.Contains("30 frames (0.50 s)", o, "the ticks of the good samples (0 to 29/60 s), nothing towards the wild one");
        }

        [Test]
        public void TheSpanLimitIsSixHoursOfFramesOrHeadSamples()
        {
            double max = SessionReconstructor.MaxSpanSeconds;
            Assert.AreEqual(6 * 3600.0, max, "the limit the CLI README states");
            Session Heads(double last) => new Session
            {
                samples = new[]
                {
                    new DeviceSample(0, new DevicePose(new Vec3(0f, 1.6f, 0f), Quat.Identity, true, 100.0)),
                    new DeviceSample(1, new DevicePose(Vec3.Zero, Quat.Identity, true, 1e12)),
                    new DeviceSample(0, new DevicePose(new Vec3(0f, 1.6f, 0f), Quat.Identity, true, last)),
                },
            };
            Assert.DoesNotThrow(() => SessionReconstructor.CheckTimeSpan("s", Heads(100.0 + max)), "a controller's date does not count");
            Assert.Throws<CliError>(() => SessionReconstructor.CheckTimeSpan("s", Heads(100.0 + max + 1.0)));

            var truth = new Session();
            var joints = new Vec3[2 * Skeleton.JointCount];
            var rotations = new Quat[2 * Skeleton.JointCount];
            truth.SetGroundTruth(new[] { 0.0, max }, new Vec3[2], joints, rotations);
            Assert.DoesNotThrow(() => SessionReconstructor.CheckTimeSpan("t", truth));
            truth.SetGroundTruth(new[] { 0.0, max + 1.0 }, new Vec3[2], joints, rotations);
            var error = Assert.Throws<CliError>(() => SessionReconstructor.CheckTimeSpan("t", truth));
            Assert.AreEqual(ExitCode.Input, error.Code);
            StringAssert.Contains("ground-truth frames span", error.Message);
        }

        [Test]
        public void AFutureDatedHeadSampleIsDroppedWithoutHoldingBackTheReplay()
        {
            // Head sample 30 of 90 dated a minute ahead: delivered in its place, dropped by the tracker, and the
            // samples after it still reach their ticks (held back until its date they would leave the head gone).
            string session = Craft(PathOf("future.egosession"), 90, withTruth: true, headTime: i => i == 30 ? 60.0 + i / 60.0 : i / 60.0);
            int rc = Run(out string o, out string e, "eval", session, "--model", _model.Path, "--steps", "1", "--json");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            using var doc = System.Text.Json.JsonDocument.Parse(o);
            var tracker = doc.RootElement.GetProperty("overall").GetProperty("tracker");
            Assert.AreEqual(1, tracker.GetProperty("dropped_ahead").GetInt64());
            Assert.AreEqual(0, tracker.GetProperty("held_ticks").GetInt64(), "the head never went missing");
            Assert.AreEqual(90, tracker.GetProperty("ticks").GetInt64());
        }

        // ---- batches with a bad file ---------------------------------------------------------------------------------

        string BatchFolder(string name)
        {
            string folder = PathOf(name);
            Craft(Path.Combine(folder, "walk.egosession"), 90, withTruth: true);
            Craft(Path.Combine(folder, "corrupt.egosession"), 60, withTruth: true, frameTime: f => f == 59 ? 1e6 : f / 60.0); // within the reader's 1e7 s bound, beyond the 6 h span
            File.WriteAllText(Path.Combine(folder, "notes.egosession"), "not a session");
            return folder;
        }

        [Test]
        public void EvalReportsTheBadFilesOfAFolderAndTablesTheRest()
        {
            string folder = BatchFolder("eval-batch");
            int rc = Run(out string o, out string e, "eval", folder, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Input, rc, "non-zero at the end");
            StringAssert.Contains("MPJPE", o, "the table of the sessions that worked");
            StringAssert.Contains("walk", o);
            StringAssert.Contains("2 of 3 session(s) failed", e);
            StringAssert.Contains(Path.Combine(folder, "notes.egosession") + ": not a readable session", e);
            StringAssert.Contains(Path.Combine(folder, "corrupt.egosession") + ": its ground-truth frames span", e);
            AssertNoStackTrace(e);

            rc = Run(out o, out e, "eval", folder, "--model", _model.Path, "--steps", "1", "--json");
            Assert.AreEqual(ExitCode.Input, rc);
            using var doc = System.Text.Json.JsonDocument.Parse(o);
            Assert.AreEqual(1, doc.RootElement.GetProperty("sessions").GetArrayLength());
            Assert.AreEqual(90, doc.RootElement.GetProperty("overall").GetProperty("frames").GetInt32(), "only walk counts");
            var failed = doc.RootElement.GetProperty("failed");
            Assert.AreEqual(2, failed.GetArrayLength());
            StringAssert.EndsWith("corrupt.egosession", failed[0].GetProperty("file").GetString());
            StringAssert.StartsWith("not a readable session", failed[1].GetProperty("reason").GetString());
        }

        [Test]
        public void DemoReportsTheBadFilesOfAFolderAndWritesTheRest()
        {
            string folder = BatchFolder("demo-batch");
            string outDir = PathOf("demo-batch-out");
            int rc = Run(out string o, out string e, "demo", "--sessions", folder, "--out", outDir, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Input, rc, "non-zero at the end");
            StringAssert.Contains("MPJPE", o);
            foreach (string f in new[] { "walk.bvh", "walk.truth.bvh", "walk.png", "metrics.json" })
                Assert.IsTrue(File.Exists(Path.Combine(outDir, f)), f);
            Assert.IsFalse(File.Exists(Path.Combine(outDir, "corrupt.bvh")));
            StringAssert.Contains("2 of 3 session(s) failed", e);
            StringAssert.Contains("notes.egosession: not a readable session", e);
            StringAssert.Contains("corrupt.egosession: its ground-truth frames span", e);
            using var doc = System.Text.Json.JsonDocument.Parse(File.ReadAllText(Path.Combine(outDir, "metrics.json")));
            Assert.AreEqual(2, doc.RootElement.GetProperty("failed").GetArrayLength());
        }

        // ---- --model -------------------------------------------------------------------------------------------------

        [Test]
        public void AModelPathThatIsAFileIsCalledAFile()
        {
            string session = Craft(PathOf("model-walk.egosession"), 30, withTruth: true);
            int rc = Run(out _, out string e, "eval", session, "--model", session);
            Assert.AreEqual(ExitCode.Model, rc);
            StringAssert.Contains(session + " is a file, not a model folder", e);
            StringAssert.Contains("a model folder holds egomdm.json, egomdm_encoder.onnx and egomdm_denoiser.onnx", e);

            string manifest = Path.Combine(_model.Path, "egomdm.json");
            Assert.AreEqual(ExitCode.Model, Run(out _, out string e2, "bench", "--model", manifest));
            StringAssert.Contains("Pass its folder: --model " + Path.GetFullPath(_model.Path), e2);

            Assert.AreEqual(ExitCode.Model, Run(out _, out string e3, "eval", session, "--model", PathOf("no-such-model")));
            StringAssert.Contains("no-such-model: no such folder", e3);
        }

        // ---- outputs that are inputs ---------------------------------------------------------------------------------

        [Test]
        public void ReconstructRefusesToWriteOverItsInputs()
        {
            string session = Craft(PathOf("keep.egosession"), 30, withTruth: true);
            byte[] before = File.ReadAllBytes(session);
            string manifest = Path.Combine(_model.Path, "egomdm.json");
            byte[] manifestBefore = File.ReadAllBytes(manifest);
            string sameByAnotherName = Path.Combine(_dir, "sub", "..", "keep.egosession");
            string[][] refused =
            {
                new[] { "--out", session },
                new[] { "--out", sameByAnotherName },
                new[] { "--out", PathOf("ok.bvh"), "--png", session },
                new[] { "--out", manifest },
            };
            foreach (string[] outputs in refused)
            {
                var args = new System.Collections.Generic.List<string> { "reconstruct", session, "--model", _model.Path, "--steps", "1" };
                args.AddRange(outputs);
                int rc = Run(out _, out string e, args.ToArray());
                Assert.AreEqual(ExitCode.Usage, rc, string.Join(" ", outputs));
                StringAssert.Contains("writing it would destroy the input", e);
            }
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e2, "reconstruct", session, "--model", _model.Path,
                "--out", PathOf("twice.out"), "--png", PathOf("twice.out")));
            StringAssert.Contains("one output would overwrite the other", e2);
            CollectionAssert.AreEqual(before, File.ReadAllBytes(session), "the session is intact");
            CollectionAssert.AreEqual(manifestBefore, File.ReadAllBytes(manifest), "the model is intact");
            Assert.IsFalse(File.Exists(PathOf("ok.bvh")), "refused before anything is written");
        }

        [Test]
        public void DemoRefusesOutputsThatAreItsInputsOrEachOther()
        {
            string sessions = PathOf("demo-guard");
            string session = Craft(Path.Combine(sessions, "walk.egosession"), 30, withTruth: true);
            byte[] before = File.ReadAllBytes(session);
            string outDir = PathOf("demo-guard-out");
            Directory.CreateDirectory(outDir);
            // An output path that is a link to the session: writing the BVH would go through it into the session.
            File.CreateSymbolicLink(Path.Combine(outDir, "walk.bvh"), session);
            int rc = Run(out _, out string e, "demo", "--sessions", sessions, "--out", outDir, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Usage, rc, e);
            StringAssert.Contains("writing it would destroy the input", e);
            CollectionAssert.AreEqual(before, File.ReadAllBytes(session), "the session is intact");

            // Two sessions of one name in different folders would write one walk.bvh.
            string twins = PathOf("demo-twins");
            Craft(Path.Combine(twins, "a", "walk.egosession"), 30, withTruth: true);
            Craft(Path.Combine(twins, "b", "walk.egosession"), 30, withTruth: true);
            rc = Run(out _, out string e2, "demo", "--sessions", twins, "--out", PathOf("demo-twins-out"), "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Usage, rc, e2);
            StringAssert.Contains("one output would overwrite the other", e2);
            Assert.IsFalse(Directory.Exists(PathOf("demo-twins-out")), "refused before anything is written");
        }
    }
}
