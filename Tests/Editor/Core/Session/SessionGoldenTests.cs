using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Cross-language checks with Tests/Golden/session: the Python writer's file must equal the C# writer's bytes
    /// for the same content, and the C#-written crashed recording (read by Training~/tests/test_session.py) must
    /// stay what this code writes. EGOMDM_WRITE_GOLDEN=1 rewrites the C# file.
    /// </summary>
    public class SessionGoldenTests
    {
        static string PathOf(string name) => Path.Combine(GoldenFile.Directory, "session", name);

        [Test]
        public void PythonWrittenSessionReadsBackExactly()
        {
            string path = PathOf(SessionTestData.PythonGoldenName);
            if (!File.Exists(path)) Assert.Fail("golden session file missing; run: cd Training~ && python3 -m egomdm_train.session --write-golden");
            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            SessionAssert.SessionsEqual(SessionTestData.GoldenSession(), r.Session);
            Assert.AreEqual("Gr\u00fc\u00dfe \u2713", r.Session.metadata.GetTag("note"));
        }

        [Test]
        public void CSharpWriterIsByteIdenticalToPythonWriter()
        {
            string path = PathOf(SessionTestData.PythonGoldenName);
            if (!File.Exists(path)) Assert.Fail("golden session file missing; run: cd Training~ && python3 -m egomdm_train.session --write-golden");
            byte[] python = File.ReadAllBytes(path);
            byte[] csharp = SessionWriter.ToBytes(SessionTestData.GoldenSession(), SessionTestData.GoldenSamplesPerChunk, SessionTestData.GoldenFramesPerChunk);
            Assert.AreEqual(python.Length, csharp.Length, "length");
            for (int i = 0; i < python.Length; i++)
                if (python[i] != csharp[i]) Assert.Fail($"first difference at byte {i}: python 0x{python[i]:X2}, C# 0x{csharp[i]:X2}");
        }

        [Test]
        public void CrashedLiveRecordingGoldenIsCurrent()
        {
            byte[] bytes = SessionTestData.CrashedLiveRecording();
            string path = PathOf(SessionTestData.CSharpLiveName);
            if (Environment.GetEnvironmentVariable("EGOMDM_WRITE_GOLDEN") == "1")
            {
                Directory.CreateDirectory(Path.GetDirectoryName(path));
                File.WriteAllBytes(path, bytes);
            }
            Assert.IsTrue(File.Exists(path), "missing " + path + " (run the tests once with EGOMDM_WRITE_GOLDEN=1)");
            CollectionAssert.AreEqual(File.ReadAllBytes(path), bytes);

            SessionReadResult r = SessionReader.Read(bytes);
            var kinds = new List<SessionDamageKind>();
            foreach (SessionDamage d in r.Damage) kinds.Add(d.Kind);
            CollectionAssert.AreEqual(new[] { SessionDamageKind.TruncatedChunk, SessionDamageKind.MissingEnd }, kinds);
            Assert.AreEqual(6, r.Damage[0].Sequence);
            Assert.AreEqual(bytes.Length - 18, r.Damage[0].Offset);
            Assert.AreEqual(12, r.Session.samples.Length);
            Assert.AreEqual(4, r.Session.FrameCount);
            var types = new List<string>();
            foreach (SessionChunkInfo c in r.Chunks) types.Add(SessionFormat.TypeName(c.Type));
            CollectionAssert.AreEqual(new[] { "META", "DEVS", "BODY", "DEVS", "DEVS", "BODY" }, types);
        }

        /// <summary>A time-range entry of damage.txt: (1, time) when known, (0, 0) for NaN (open or untimed).</summary>
        static void AssertTime(double[] when, int at, double actual, string what)
        {
            if (when[at] == 0) { Assert.IsTrue(double.IsNaN(actual), $"{what}: expected none, got {actual:R}"); return; }
            Assert.IsFalse(double.IsNaN(actual), what + ": expected " + when[at + 1].ToString("R"));
            // The golden values are round-trip decimals of the same doubles; allow only a parse rounding.
            Assert.AreEqual(when[at + 1], actual, 1e-15 * Math.Max(1.0, Math.Abs(when[at + 1])), what);
        }

        [Test]
        public void DamageFindingsMatchThePythonReader()
        {
            string golden = Path.Combine("session", "damage.txt");
            if (!File.Exists(Path.Combine(GoldenFile.Directory, golden))) Assert.Fail("golden session file missing; run: cd Training~ && python3 -m egomdm_train.session --write-golden");
            GoldenFile g = GoldenFile.Load(golden);
            byte[] clean = File.ReadAllBytes(PathOf(SessionTestData.PythonGoldenName));
            int cases = 0, refused = 0;
            for (int k = 0; g.Has($"case{k}_cut"); k++, cases++)
            {
                int cut = (int)g.Scalar($"case{k}_cut");
                byte[] data = new byte[cut < 0 ? clean.Length : cut];
                Array.Copy(clean, data, data.Length);
                double[] xor = g.Get($"case{k}_xor");
                for (int i = 0; i + 1 < xor.Length; i += 2) data[(int)xor[i]] ^= (byte)xor[i + 1];
                if (g.Has($"case{k}_refused"))
                {
                    Assert.Throws<SessionFormatException>(() => SessionReader.Read(data), "case " + k);
                    refused++;
                    continue;
                }
                SessionReadResult r = SessionReader.Read(data);
                var found = new List<double>();
                foreach (SessionDamage d in r.Damage) { found.Add((int)d.Kind); found.Add(d.Offset); found.Add(d.Length); found.Add(d.Sequence); }
                if (found.Count == 0) found.Add(-1);
                CollectionAssert.AreEqual(g.Get($"case{k}_damage"), found, $"case {k}: {string.Join("; ", r.Damage)}");
                var lost = new List<double>();
                foreach (SessionDamage d in r.Damage) { lost.Add(d.ChunkType); lost.Add(d.LostSamples); lost.Add(d.LostFrames); }
                if (lost.Count == 0) lost.Add(-1);
                CollectionAssert.AreEqual(g.Get($"case{k}_lost"), lost, $"case {k}: chunk type, samples and frames lost");
                double[] when = g.Get($"case{k}_when");
                Assert.AreEqual(r.Damage.Count == 0 ? 1 : 4 * r.Damage.Count, when.Length, "case " + k);
                for (int i = 0; i < r.Damage.Count; i++)
                {
                    AssertTime(when, 4 * i, r.Damage[i].LostFrom, $"case {k}, finding {i}: LostFrom");
                    AssertTime(when, 4 * i + 2, r.Damage[i].LostTo, $"case {k}, finding {i}: LostTo");
                }
                double[] counts = g.Get($"case{k}_counts");
                Assert.AreEqual(counts[0], r.Session.samples.Length, "case " + k);
                Assert.AreEqual(counts[1], r.Session.FrameCount, "case " + k);
                Assert.AreEqual(counts[2], r.Chunks.Count, "case " + k);
            }
            Assert.GreaterOrEqual(cases, 30);
            // The bounds cases (values on the physical bounds kept, a step beyond dropped) must stay in the file.
            double[] bounds = g.Get("bounds_cases");
            Assert.GreaterOrEqual(bounds.Length, 4, "bounds cases");
            foreach (double b in bounds)
                CollectionAssert.Contains(g.Get($"case{(int)b}_damage"), (double)(int)SessionDamageKind.InvalidValues, "bounds case " + b);
            TestContext.WriteLine($"{cases} damaged files, {refused} refused, findings identical to Python's");
        }
    }
}
