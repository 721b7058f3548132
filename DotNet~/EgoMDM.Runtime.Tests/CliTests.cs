using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using EgoMDM.Cli;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>The `egomdm` verbs end to end on a tiny model and a synthetic session: outputs, exit codes, messages.</summary>
    [NonParallelizable]
    public class CliTests : CliTestFolder
    {
        protected override string FolderPrefix => "egomdm-cli-";

        [OneTimeSetUp]
        public void Setup()
        {
            WriteSession(Path.Combine(_dir, "walk.egosession"), 90, withTruth: true);
            WriteSession(Path.Combine(_dir, "nobody.egosession"), 30, withTruth: false);
            File.WriteAllText(Path.Combine(_dir, "notes.egosession"), "not a session");
        }

        static void WriteSession(string path, int frames, bool withTruth)
        {
            var session = new Session();
            session.metadata = SessionMetadata.ForHeadAndControllers(72f);
            var samples = new System.Collections.Generic.List<DeviceSample>();
            int n = frames * 72 / 60;
            for (int i = 0; i < n; i++)
            {
                double t = i / 72.0;
                var head = new Vec3(0.1f * (float)Math.Sin(t), 1.6f, 0.3f * (float)t);
                samples.Add(new DeviceSample(0, new DevicePose(head, Quat.Identity, true, t)));
                samples.Add(new DeviceSample(1, new DevicePose(head + new Vec3(-0.3f, -0.5f, 0.2f), Quat.Identity, true, t)));
                samples.Add(new DeviceSample(2, new DevicePose(head + new Vec3(0.3f, -0.5f, 0.2f), Quat.Identity, true, t)));
            }
            session.samples = samples.ToArray();
            if (withTruth)
            {
                var times = new double[frames];
                var roots = new Vec3[frames];
                var joints = new Vec3[frames * 22];
                var rots = new Quat[frames * 22];
                BodyShape shape = BodyShape.Default;
                for (int f = 0; f < frames; f++)
                {
                    times[f] = f / 60.0;
                    roots[f] = new Vec3(0.1f * (float)Math.Sin(times[f]), 0.95f, 0.3f * (float)times[f]);
                    BodyPose p = BodyPose.Rest(shape, roots[f]);
                    for (int j = 0; j < 22; j++) { joints[f * 22 + j] = p.Position(j); rots[f * 22 + j] = Quat.Identity; }
                }
                session.SetGroundTruth(times, roots, joints, rots);
            }
            SessionWriter.WriteFile(path, session);
        }

        [TestCase("demo"), TestCase("reconstruct"), TestCase("eval"), TestCase("bench")]
        public void EveryVerbHasHelp(string verb)
        {
            Assert.AreEqual(ExitCode.Ok, Run(out string o, out _, verb, "--help"));
            StringAssert.StartsWith("usage: egomdm " + verb, o);
        }

        [Test]
        public void UsageErrorsExitWithOne()
        {
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e1));
            StringAssert.Contains("usage: egomdm", e1);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e2, "fly"));
            StringAssert.Contains("unknown command 'fly'", e2);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e3, "eval", _dir, "--steps", "0"));
            StringAssert.Contains("--steps must be between 1 and 1000", e3);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e4, "eval", _dir, "--masking", "half"));
            StringAssert.Contains("none|seed|left|right|both", e4);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e5, "reconstruct", Path.Combine(_dir, "walk.egosession")));
            StringAssert.Contains("--out FILE.bvh is required", e5);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e6, "bench", "--frobnicate"));
            StringAssert.Contains("unknown option '--frobnicate'", e6);
            Assert.AreEqual(ExitCode.Usage, Run(out _, out _, "eval"));
        }

        [Test]
        public void InputErrorsExitWithTwo()
        {
            Assert.AreEqual(ExitCode.Input, Run(out _, out string e1, "eval", Path.Combine(_dir, "missing.egosession"), "--model", _model.Path));
            StringAssert.Contains("no such file or folder", e1);
            Assert.AreEqual(ExitCode.Input, Run(out _, out string e2, "eval", Path.Combine(_dir, "notes.egosession"), "--model", _model.Path));
            StringAssert.Contains("not a readable session", e2);
            StringAssert.Contains("make_sessions", e2, "the message says how to get a session");
            Assert.AreEqual(ExitCode.Input, Run(out _, out _, "eval", Path.Combine(_dir, "nobody.egosession"), "--model", _model.Path));
            // An output path under a regular file can never be created.
            string blocked = Path.Combine(_dir, "walk.egosession", "sub", "x.bvh");
            Assert.AreEqual(ExitCode.Input, Run(out _, out string e3, "reconstruct", Path.Combine(_dir, "walk.egosession"), "--out", blocked,
                "--model", _model.Path, "--steps", "1"));
            StringAssert.Contains("cannot write", e3);
        }

        [Test]
        public void ModelErrorsExitWithThree()
        {
            Assert.AreEqual(ExitCode.Model, Run(out _, out string e, "eval", Path.Combine(_dir, "walk.egosession"), "--model", _dir));
            StringAssert.Contains("egomdm.json not found", e);
            using var wrong = new TinyModelFolder { JsonHidden = 12 }.Write();
            Assert.AreEqual(ExitCode.Model, Run(out _, out string e2, "bench", "--model", wrong.Path));
            StringAssert.Contains("says hidden 12", e2);
        }

        [Test]
        public void ReconstructWritesABvhAndAFilmstrip()
        {
            string bvh = Path.Combine(_dir, "out", "walk.bvh"), png = Path.Combine(_dir, "out", "walk.png");
            int rc = Run(out string o, out string e, "reconstruct", Path.Combine(_dir, "walk.egosession"), "--out", bvh, "--png", png,
                "--model", _model.Path, "--steps", "2");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            StringAssert.Contains("90 frames", o);
            string text = File.ReadAllText(bvh);
            StringAssert.StartsWith("HIERARCHY", text);
            StringAssert.Contains("Frames: 90", text);
            byte[] head = new byte[8];
            using (var f = File.OpenRead(png)) f.ReadExactly(head, 0, 8);
            CollectionAssert.AreEqual(new byte[] { 0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A }, head, "PNG signature");
        }

        [Test]
        public void EvalPrintsJsonWithEveryMetric()
        {
            int rc = Run(out string o, out string e, "eval", Path.Combine(_dir, "walk.egosession"), "--model", _model.Path, "--json",
                "--masking", "left", "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            using var doc = System.Text.Json.JsonDocument.Parse(o);
            var overall = doc.RootElement.GetProperty("overall");
            Assert.AreEqual(90, overall.GetProperty("frames").GetInt32());
            Assert.Greater(overall.GetProperty("mpjpe_cm").GetDouble(), 0.0);
            Assert.Greater(overall.GetProperty("hpe_masked_cm").GetDouble(), 0.0, "left hand masked throughout");
            Assert.AreEqual("left", doc.RootElement.GetProperty("masking").GetString());
        }

        /// <summary>One eval of walk.egosession at K = 1 with --option value: the overall metric and the option's
        /// value as the JSON report records it.</summary>
        double EvalWith(string option, string value, string reportedKey, string metric, out double reported)
        {
            int rc = Run(out string o, out string e, "eval", Path.Combine(_dir, "walk.egosession"), "--model", _model.Path, "--json",
                "--steps", "1", "--" + option, value);
            Assert.AreEqual(ExitCode.Ok, rc, e);
            using var doc = System.Text.Json.JsonDocument.Parse(o);
            reported = doc.RootElement.GetProperty(reportedKey).GetDouble();
            return doc.RootElement.GetProperty("overall").GetProperty(metric).GetDouble();
        }

        void AssertOutOfRangeIsRefused(string option, string value)
        {
            int bad = Run(out _, out string err, "eval", Path.Combine(_dir, "walk.egosession"), "--model", _model.Path, "--" + option, value);
            Assert.AreNotEqual(ExitCode.Ok, bad);
            StringAssert.Contains(option, err);
        }

        [TestCase("foot-plant", "foot_plant", "jitter_1e2_m_s3", "0", "1", "2")]
        [TestCase("leg-softness", "leg_softness", "lpe_cm", "0", "0.5", "0.7")]
        public void EvalIkOptionReachesTheTracker(string option, string reportedKey, string metric, string low,
            string high, string outOfRange)
        {
            double atLow = EvalWith(option, low, reportedKey, metric, out double reportedLow);
            double atHigh = EvalWith(option, high, reportedKey, metric, out double reportedHigh);
            Assert.AreEqual(double.Parse(low, System.Globalization.CultureInfo.InvariantCulture), reportedLow);
            Assert.AreEqual(double.Parse(high, System.Globalization.CultureInfo.InvariantCulture), reportedHigh);
            Assert.AreNotEqual(atLow, atHigh, $"--{option} changes the reconstruction ({metric})");
            AssertOutOfRangeIsRefused(option, outOfRange);
        }

        [Test]
        public void EvalFilterOptionSmoothsReportsItsLagAndTheGroundTruthsOwnFigures()
        {
            string walk = Path.Combine(_dir, "walk.egosession");
            Assert.AreEqual(ExitCode.Ok, Run(out string off, out string e1, "eval", walk, "--model", _model.Path, "--steps", "1", "--json"), e1);
            Assert.AreEqual(ExitCode.Ok, Run(out string on, out string e2, "eval", walk, "--model", _model.Path, "--steps", "1", "--json",
                "--filter", "1,0.5"), e2);
            using var a = System.Text.Json.JsonDocument.Parse(off);
            using var b = System.Text.Json.JsonDocument.Parse(on);
            Assert.AreEqual("off", a.RootElement.GetProperty("filter").GetString());
            Assert.AreEqual(System.Text.Json.JsonValueKind.Null, a.RootElement.GetProperty("filter_lag_frames").ValueKind);
            Assert.AreEqual("1,0.5,1", b.RootElement.GetProperty("filter").GetString());
            Assert.Greater(b.RootElement.GetProperty("filter_lag_frames").GetDouble(), 0.0);
            var ja = a.RootElement.GetProperty("overall");
            var jb = b.RootElement.GetProperty("overall");
            Assert.Less(jb.GetProperty("jitter_1e2_m_s3").GetDouble(), ja.GetProperty("jitter_1e2_m_s3").GetDouble());
            // The ground truth's own figures do not depend on the reconstruction.
            double ta = ja.GetProperty("ground_truth").GetProperty("jitter_1e2_m_s3").GetDouble();
            Assert.Greater(ta, 0.0);
            Assert.AreEqual(ta, jb.GetProperty("ground_truth").GetProperty("jitter_1e2_m_s3").GetDouble());
            Assert.AreEqual(ExitCode.Ok, Run(out string table, out string e3, "eval", walk, "--model", _model.Path, "--steps", "1"), e3);
            StringAssert.Contains("ground truth", table);
            foreach (string bad in new[] { "1", "0,1", "1,-2", "x,1", "1,1,0" })
                AssertOutOfRangeIsRefused("filter", bad);
        }

        [Test]
        public void EvalSkipsSessionsWithoutTruthAndTable()
        {
            int rc = Run(out string o, out string e, "eval", Path.Combine(_dir, "walk.egosession"), Path.Combine(_dir, "nobody.egosession"),
                "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            StringAssert.Contains("MPJPE", o);
            StringAssert.Contains("no ground truth", e);
        }

        [Test]
        public void DemoWritesEverything()
        {
            string sessions = Path.Combine(_dir, "demo-sessions");
            Directory.CreateDirectory(sessions);
            File.Copy(Path.Combine(_dir, "walk.egosession"), Path.Combine(sessions, "walk.egosession"), true);
            string outDir = Path.Combine(_dir, "demo-out");
            int rc = Run(out string o, out string e, "demo", "--sessions", sessions, "--out", outDir, "--model", _model.Path, "--steps", "1");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            foreach (string f in new[] { "walk.bvh", "walk.truth.bvh", "walk.png", "metrics.json" })
                Assert.IsTrue(File.Exists(Path.Combine(outDir, f)), f);
            StringAssert.Contains("MPJPE", o);
        }

        [Test]
        public void BenchReportsLatencyAndAllocation()
        {
            int rc = Run(out string o, out string e, "bench", "--model", _model.Path, "--frames", "60", "--warmup", "30", "--json", "--avatars", "2");
            Assert.AreEqual(ExitCode.Ok, rc, e);
            using var doc = System.Text.Json.JsonDocument.Parse(o);
            Assert.AreEqual(2, doc.RootElement.GetProperty("avatars").GetInt32());
            Assert.Less(doc.RootElement.GetProperty("bytes_per_frame").GetDouble(), 24.0, "no per-frame allocation");
            Assert.Greater(doc.RootElement.GetProperty("total_ms").GetProperty("p50").GetDouble(), 0.0);
            foreach (string mode in new[] { "batched", "one_by_one" })
            {
                JsonElement m = doc.RootElement.GetProperty(mode);
                Assert.Less(m.GetProperty("bytes_per_frame").GetDouble(), 24.0, mode + ": no per-frame allocation");
                Assert.Greater(m.GetProperty("per_avatar_ms").GetProperty("p99").GetDouble(), 0.0, mode);
            }
        }

        [Test]
        public void BenchCurveWritesTheTableAndThePlot()
        {
            string png = Path.Combine(_dir, "curve.png");
            int rc = Run(out string o, out string e, "bench", "--model", _model.Path, "--avatars-curve", "--max-avatars", "4",
                "--frames", "20", "--warmup", "5", "--json", "--png", png);
            Assert.AreEqual(ExitCode.Ok, rc, e);
            using var doc = System.Text.Json.JsonDocument.Parse(o.Substring(0, o.IndexOf('\n')));
            JsonElement curve = doc.RootElement.GetProperty("curve");
            Assert.AreEqual(3, curve.GetArrayLength(), "1, 2 and 4 avatars");
            Assert.AreEqual(4, curve[2].GetProperty("avatars").GetInt32());
            byte[] bytes = File.ReadAllBytes(png);
            Assert.Greater(bytes.Length, 1000);
            CollectionAssert.AreEqual(new byte[] { 0x89, (byte)'P', (byte)'N', (byte)'G' }, bytes.Take(4).ToArray(), "a PNG file");
            Assert.AreEqual(ExitCode.Usage, Run(out _, out string e2, "bench", "--model", _model.Path, "--png", png));
            StringAssert.Contains("--avatars-curve", e2);
        }
    }
}
