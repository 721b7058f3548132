using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The CLI's files and warnings: the damage warning names the lost chunks, what they held and when, and no
    /// output replaces an input or a recording, whole or in part.
    /// </summary>
    [NonParallelizable]
    public class CliOutputTests : CliTestFolder
    {
        protected override string FolderPrefix => "egomdm-cli-out-";

        /// <summary>90 frames of a walk: 324 samples (head, left, right at 72 Hz) in DEVS chunks of 100, BODY in chunks of 60.</summary>
        static byte[] Walk()
        {
            var session = new Session { metadata = SessionMetadata.ForHeadAndControllers(72f) };
            var samples = new List<DeviceSample>();
            for (int i = 0; i < 108; i++)
            {
                double t = i / 72.0;
                var head = new Vec3(0.1f * (float)Math.Sin(t), 1.6f, 0.3f * (float)t);
                samples.Add(new DeviceSample(0, new DevicePose(head, Quat.Identity, true, t)));
                samples.Add(new DeviceSample(1, new DevicePose(head + new Vec3(-0.3f, -0.5f, 0.2f), Quat.Identity, true, t)));
                samples.Add(new DeviceSample(2, new DevicePose(head + new Vec3(0.3f, -0.5f, 0.2f), Quat.Identity, true, t)));
            }
            session.samples = samples.ToArray();
            const int frames = 90;
            var times = new double[frames];
            var roots = new Vec3[frames];
            var joints = new Vec3[frames * 22];
            var rots = new Quat[frames * 22];
            for (int f = 0; f < frames; f++)
            {
                times[f] = f / 60.0;
                roots[f] = new Vec3(0.1f * (float)Math.Sin(times[f]), 0.95f, 0.3f * (float)times[f]);
                BodyPose p = BodyPose.Rest(BodyShape.Default, roots[f]);
                for (int j = 0; j < 22; j++) { joints[f * 22 + j] = p.Position(j); rots[f * 22 + j] = Quat.Identity; }
            }
            session.SetGroundTruth(times, roots, joints, rots);
            return SessionWriter.ToBytes(session, 100, 60);
        }

        [Test]
        public void DamageWarningSaysWhichChunksWereLostAndWhen()
        {
            byte[] bytes = Walk();
            SessionReadResult clean = SessionReader.Read(bytes);
            Assert.IsTrue(clean.IsClean);
            SessionChunkInfo devs = clean.Chunks[2];  // DEVS #2: samples 100..199
            Assert.AreEqual(SessionFormat.TypeDevices, devs.Type);
            bytes[devs.Offset + 16 + 6 + 38 * 10 + 12] ^= 0x08;
            SessionChunkInfo body = clean.Chunks[clean.Chunks.Count - 2];  // BODY #6: frames 60..89, cut off below
            string path = Path.Combine(_dir, "damaged.egosession");
            var cut = new byte[body.Offset + 700];
            Array.Copy(bytes, cut, cut.Length);
            File.WriteAllBytes(path, cut);

            string bvh = Path.Combine(_dir, "damaged.bvh");
            int rc = Run(out string o, out string e, "reconstruct", path, "--out", bvh, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            StringAssert.Contains($"warning: {path}: damaged, 3 findings; every intact chunk was used:", e);
            StringAssert.Contains($"  chunk #2 DEVS at byte {devs.Offset}: CRC mismatch, {20 + devs.PayloadLength} bytes skipped; " +
                "100 samples lost, between 0.458 s and 0.917 s\n", e);  // sample 99 is at 33/72 s, sample 200 at 66/72 s
            StringAssert.Contains($"  chunk #6 BODY at byte {body.Offset}: cut off (the file ends inside it), 700 bytes skipped; " +
                "30 body frames lost, after 0.983 s\n", e);  // the last frame kept is 59/60 s
            StringAssert.Contains($"  at byte {cut.Length}: no END chunk: the recording was not closed; after 1.486 s\n", e);  // 107/72 s

            // eval reads sessions the same way and warns the same way.
            rc = Run(out _, out string e2, "eval", path, "--model", _model.Path, "--steps", "1", "--json");
            Assert.AreEqual(ExitCode.Ok, rc, e2);
            StringAssert.Contains($"chunk #2 DEVS at byte {devs.Offset}: CRC mismatch", e2);
        }

        [Test]
        public void FindingsOfEveryKindReadAsSentences()
        {
            var cases = new[]
            {
                new SessionDamage(SessionDamageKind.BadSync, 500, 40, 3, "m", 0, -1, -1, 1.25, 1.5),
                new SessionDamage(SessionDamageKind.InvalidValues, 900, 198, 4, "DEVS: 2 samples with a non-finite timestamp dropped, 0 with non-finite position or rotation repaired",
                    SessionFormat.TypeDevices, 2, 0, 2.0, 2.5),
                new SessionDamage(SessionDamageKind.CountMismatch, 2000, 0, 9, "END counts 10 samples and 3 frames, 8 and 3 were found",
                    SessionFormat.TypeEnd, 2, 0, double.NaN, double.NaN),
            };
            Assert.AreEqual("chunk #3 at byte 500: no chunk marker where a chunk should start, 40 bytes skipped; what it held is unknown, between 1.250 s and 1.500 s",
                SessionFiles.Describe(cases[0]));
            Assert.AreEqual("chunk #4 DEVS at byte 900: invalid values (DEVS: 2 samples with a non-finite timestamp dropped, 0 with non-finite position or rotation repaired); 2 samples lost, between 2.000 s and 2.500 s",
                SessionFiles.Describe(cases[1]));
            Assert.AreEqual("chunk #9 END at byte 2000: END totals differ from the chunks found (END counts 10 samples and 3 frames, 8 and 3 were found)",
                SessionFiles.Describe(cases[2]));
        }

        [Test]
        public void OutputOverAnotherRecordingIsRefusedAndTheRecordingKept()
        {
            // The input itself is refused before any work (CliRefusalTests); a *different* recording given as an
            // output is not an input, so the writers' own guard is what keeps it.
            string path = Path.Combine(_dir, "keep.egosession");
            string other = Path.Combine(_dir, "other.egosession");
            byte[] bytes = Walk();
            File.WriteAllBytes(path, bytes);
            File.WriteAllBytes(other, bytes);
            int rc = Run(out _, out string e, "reconstruct", path, "--out", other, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Usage, rc, e);
            StringAssert.Contains($"{other} is a recorded session: refusing to replace it with a BVH", e);
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(other), "the recording is intact");
            string bvh = Path.Combine(_dir, "keep.bvh");
            rc = Run(out _, out e, "reconstruct", path, "--out", bvh, "--png", other, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Usage, rc, e);
            StringAssert.Contains("refusing to replace it with a PNG", e);
            CollectionAssert.AreEqual(bytes, File.ReadAllBytes(other));
        }

        [Test]
        public void OutputsReplaceEarlierFilesWholeAndLeaveNoTemporaryFiles()
        {
            string path = Path.Combine(_dir, "whole.egosession");
            File.WriteAllBytes(path, Walk());
            string outDir = Path.Combine(_dir, "whole-out");
            Directory.CreateDirectory(outDir);
            string bvh = Path.Combine(outDir, "whole.bvh"), png = Path.Combine(outDir, "whole.png");
            File.WriteAllText(bvh, new string('x', 50000));
            File.WriteAllText(png, "old");
            int rc = Run(out _, out string e, "reconstruct", path, "--out", bvh, "--png", png, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            StringAssert.StartsWith("HIERARCHY", File.ReadAllText(bvh));
            StringAssert.Contains("Frames: 90", File.ReadAllText(bvh));
            Assert.AreEqual(0x89, File.ReadAllBytes(png)[0], "PNG signature");
            string[] left = Directory.GetFiles(outDir);
            Array.Sort(left, StringComparer.Ordinal);
            CollectionAssert.AreEqual(new[] { bvh, png }, left, "no temporary files");

            // A write that cannot happen leaves the earlier file and no temporary file either.
            string blocked = Path.Combine(outDir, "blocked.bvh");
            Directory.CreateDirectory(blocked);
            rc = Run(out _, out e, "reconstruct", path, "--out", blocked, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Input, rc, e);
            StringAssert.Contains("cannot write", e);
            Assert.AreEqual(3, Directory.GetFileSystemEntries(outDir).Length);
        }

        [Test]
        public void DemoWritesItsReportsWhole()
        {
            string sessions = Path.Combine(_dir, "demo-sessions");
            Directory.CreateDirectory(sessions);
            File.WriteAllBytes(Path.Combine(sessions, "walk.egosession"), Walk());
            string outDir = Path.Combine(_dir, "demo-out");
            int rc = Run(out _, out string e, "demo", "--sessions", sessions, "--out", outDir, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            var names = new List<string>();
            foreach (string f in Directory.GetFiles(outDir)) names.Add(Path.GetFileName(f));
            names.Sort(StringComparer.Ordinal);
            CollectionAssert.AreEqual(new[] { "metrics.json", "walk.bvh", "walk.png", "walk.truth.bvh" }, names);
            using var doc = System.Text.Json.JsonDocument.Parse(File.ReadAllText(Path.Combine(outDir, "metrics.json")));
            StringAssert.StartsWith("HIERARCHY", File.ReadAllText(Path.Combine(outDir, "walk.truth.bvh")));
        }
    }
}
