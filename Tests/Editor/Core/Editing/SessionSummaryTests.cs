using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The importer's summary against what the reader recovered, counted independently here.</summary>
    public class SessionSummaryTests
    {
        static string[] SampleFiles()
        {
            string root = Path.GetFullPath(Path.Combine(GoldenFile.Directory, "..", ".."));
            string dir = Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions");
            string[] files = Directory.Exists(dir) ? Directory.GetFiles(dir, "*" + SessionFormat.FileExtension) : new string[0];
            if (files.Length == 0) Assert.Fail("no sample sessions at " + dir);
            Array.Sort(files, StringComparer.Ordinal);
            return files;
        }

        [Test]
        public void TheBundledSessionsSummariseWhatTheirSamplesHold()
        {
            foreach (string path in SampleFiles())
            {
                byte[] bytes = File.ReadAllBytes(path);
                Assert.IsTrue(SessionSummary.TryRead(bytes, out SessionSummary s, out SessionReadResult r, out string error), error);
                string name = Path.GetFileName(path);
                Session session = r.Session;
                Assert.AreEqual(bytes.LongLength, s.FileBytes, name);
                Assert.IsFalse(s.IsDamaged, name);
                Assert.IsTrue(s.CanReplay, name);
                Assert.IsTrue(s.HasGroundTruth, name);
                Assert.AreEqual(session.FrameCount, s.GroundTruthFrames, name);
                Assert.AreEqual(session.metadata.GetTag("licence"), s.Licence, name);
                Assert.AreEqual(session.metadata.GetTag("source"), s.Source, name);
                Assert.IsNotNull(s.Source, name);
                Assert.AreEqual(session.metadata.tags.Count, s.Tags.Count, name);
                Assert.AreEqual(3, s.Devices.Count, name);

                double lo = double.MaxValue, hi = double.MinValue;
                foreach (DeviceSample d in session.samples) { lo = Math.Min(lo, d.pose.timestamp); hi = Math.Max(hi, d.pose.timestamp); }
                foreach (double t in session.frameTimes) { lo = Math.Min(lo, t); hi = Math.Max(hi, t); }
                Assert.AreEqual(hi - lo, s.Duration, 1e-9, name);
                for (int d = 0; d < 3; d++)
                {
                    DevicePose[] poses = session.SamplesOf(d);
                    Assert.AreEqual(poses.Length, s.Devices[d].SampleCount, name);
                    double rate = (poses.Length - 1) / (poses[poses.Length - 1].timestamp - poses[0].timestamp);
                    Assert.AreEqual(rate, s.Devices[d].MeasuredRate, 1e-9, name);
                    Assert.AreEqual(session.metadata.devices[d].name, s.Devices[d].Name, name);
                }
            }
        }

        [Test]
        public void UntrackedSpansRunFromTheFirstUntrackedSampleToTheFirstTrackedOneAndOpenOnesToTheEnd()
        {
            Session s = ReplayTestData.Walk(2.0);
            for (int i = 0; i < s.samples.Length; i++)
            {
                DeviceSample d = s.samples[i];
                double t = d.pose.timestamp;
                if ((d.device == 1 && t >= 5.5 && t < 6.0) || (d.device == 2 && t >= 6.5)) d.pose.isTracked = false;
                s.samples[i] = d;
            }
            SessionSummary summary = SessionSummary.Of(SessionReader.Read(SessionWriter.ToBytes(s)), 0);
            Assert.AreEqual(0, summary.Devices[0].Untracked.Count);
            Assert.AreEqual(1, summary.Devices[1].Untracked.Count);
            Assert.AreEqual(1, summary.Devices[2].Untracked.Count);
            double firstLost = double.NaN, backAt = double.NaN, rightLost = double.NaN;
            foreach (DeviceSample d in s.samples)
            {
                if (d.device == 1 && !d.pose.isTracked && double.IsNaN(firstLost)) firstLost = d.pose.timestamp;
                if (d.device == 1 && d.pose.isTracked && !double.IsNaN(firstLost) && double.IsNaN(backAt)) backAt = d.pose.timestamp;
                if (d.device == 2 && !d.pose.isTracked && double.IsNaN(rightLost)) rightLost = d.pose.timestamp;
            }
            Assert.AreEqual(firstLost, summary.Devices[1].Untracked[0].Start, 1e-9);
            Assert.AreEqual(backAt, summary.Devices[1].Untracked[0].End, 1e-9);
            Assert.AreEqual(rightLost, summary.Devices[2].Untracked[0].Start, 1e-9);
            Assert.AreEqual(summary.EndTime, summary.Devices[2].Untracked[0].End, 1e-9);

            // The recorder's detector (replay-core) sees the same losses starting at the same samples.
            List<TrackingLossMarker> markers = TrackingLossMarker.Of(s);
            Assert.AreEqual(2, markers.Count);
            Assert.AreEqual(firstLost, markers.Find(m => m.Device == Device.LeftController).Start, 1e-9);

            summary.Devices[1].Untracked[0].Normalize(summary.StartTime, summary.EndTime, out float left, out float right);
            Assert.AreEqual((firstLost - summary.StartTime) / summary.Duration, left, 1e-6);
            Assert.AreEqual((backAt - summary.StartTime) / summary.Duration, right, 1e-6);
        }

        [Test]
        public void ADamagedCopyOfASampleSummarisesItsIntactPartAndListsItsDamage()
        {
            byte[] bytes = File.ReadAllBytes(SampleFiles()[0]);
            SessionReadResult clean = SessionReader.Read(bytes);
            SessionChunkInfo devs = clean.Chunks.Find(c => c.Type == SessionFormat.TypeDevices);
            bytes[(int)devs.Offset + SessionFormat.ChunkHeaderSize + 12] ^= 0x5A;
            Assert.IsTrue(SessionSummary.TryRead(bytes, out SessionSummary s, out SessionReadResult r, out string error), error);
            Assert.IsTrue(s.IsDamaged);
            Assert.AreEqual(r.Damage.Count, s.Damage.Count);
            Assert.AreEqual(r.Damage[0].ToString(), s.Damage[0]);
            int before = 0, after = 0;
            for (int d = 0; d < 3; d++) { before += clean.Session.SampleCountOf(d); after += s.Devices[d].SampleCount; }
            Assert.Less(after, before, "the damaged chunk's samples are not counted");
            List<string> warnings = s.ImportWarnings();
            Assert.AreEqual(1 + s.Damage.Count, warnings.Count);
            StringAssert.Contains("damaged", warnings[0]);
        }

        [Test]
        public void ANewerMajorVersionAndBytesThatAreNoSessionGiveOneMessageAndNoSummary()
        {
            byte[] bytes = SessionWriter.ToBytes(ReplayTestData.Walk(0.5));
            bytes[8] = 2;
            LittleEndian.WriteU32(bytes, 12, Crc32.Compute(new ReadOnlySpan<byte>(bytes, 0, 12)));
            Assert.IsFalse(SessionSummary.TryRead(bytes, out SessionSummary s, out _, out string error));
            Assert.IsNull(s);
            StringAssert.Contains("version 2.0", error);

            Assert.IsFalse(SessionSummary.TryRead(new byte[] { 1, 2, 3 }, out s, out _, out error));
            Assert.IsNull(s);
            Assert.IsNotEmpty(error);
            Assert.IsFalse(SessionSummary.TryRead(null, out s, out _, out error));
        }

        [Test]
        public void ASessionWithoutHeadSamplesSaysItCannotBeReplayed()
        {
            Session s = ReplayTestData.Walk(0.5, withHead: false);
            SessionSummary summary = SessionSummary.Of(SessionReader.Read(SessionWriter.ToBytes(s)), 0);
            Assert.IsFalse(summary.CanReplay);
            StringAssert.Contains("no head samples", summary.ReplayProblem);
            Assert.AreEqual(0, summary.Devices[0].SampleCount);
            CollectionAssert.Contains(summary.ImportWarnings(), summary.ReplayProblem);
        }
    }
}
