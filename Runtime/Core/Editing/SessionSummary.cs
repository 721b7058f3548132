using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// What the session importer shows about a recording: span, devices (rates, untracked spans), ground truth,
    /// licence and source tags, and every finding of the reader. Made from what <see cref="SessionReader"/>
    /// recovered, so a damaged file gets a summary of its intact part plus its damage; a file that cannot be read at
    /// all (not a session, a newer major version) gets none and one message (<see cref="TryRead"/>).
    /// </summary>
    public sealed class SessionSummary
    {
        /// <summary>Tag keys the inspector shows on their own lines (the rest are listed as tags).</summary>
        public const string LicenceTag = "licence", SourceTag = "source", ClipTag = "clip", DatasetTag = "dataset";

        public long FileBytes;
        public ushort MinorVersion;
        public int ChunkCount;
        /// <summary>First and last timestamp of any sample or body frame (s); both 0 for an empty session.</summary>
        public double StartTime, EndTime;
        public List<DeviceSummary> Devices = new List<DeviceSummary>();
        public bool HasGroundTruth;
        public int GroundTruthFrames;
        public float GroundTruthRate;
        /// <summary>The recorded user height (m; 0 = unknown) and whether the rest offsets (the body) were recorded.</summary>
        public float UserHeight;
        public bool HasRestOffsets;
        public double CreationTimeUnix;
        public string ModelHash = "";
        public string Licence, Source, Clip, Dataset;
        public List<KeyValuePair<string, string>> Tags = new List<KeyValuePair<string, string>>();
        /// <summary>One line per reader finding (<see cref="SessionDamage.ToString"/>); empty for a clean read.</summary>
        public List<string> Damage = new List<string>();
        public int SkippedUnknownChunks;
        /// <summary>Why the session cannot be replayed (<see cref="SessionReplay.ValidationError"/>), or null.</summary>
        public string ReplayProblem;

        public double Duration => EndTime - StartTime;
        public bool IsDamaged => Damage.Count > 0;
        public bool CanReplay => ReplayProblem == null;

        /// <summary>Reads a summary from a file's bytes. False with one message for bytes that are not a readable
        /// session (bad magic, a newer major version, too short); never throws for bad bytes.</summary>
        public static bool TryRead(byte[] data, out SessionSummary summary, out SessionReadResult result, out string error)
        {
            summary = null;
            result = null;
            error = null;
            if (data == null) { error = "no data"; return false; }
            try
            {
                result = SessionReader.Read(data);
            }
            catch (SessionFormatException e)
            {
                error = "not a readable session: " + e.Message;
                return false;
            }
            summary = Of(result, data.LongLength);
            return true;
        }

        public static SessionSummary Of(SessionReadResult result, long fileBytes)
        {
            if (result == null) throw new ArgumentNullException(nameof(result));
            Session s = result.Session;
            SessionMetadata m = s.metadata;
            var summary = new SessionSummary
            {
                FileBytes = fileBytes,
                MinorVersion = result.MinorVersion,
                ChunkCount = result.Chunks.Count,
                SkippedUnknownChunks = result.SkippedUnknownChunks,
                HasGroundTruth = s.HasGroundTruth,
                GroundTruthFrames = s.FrameCount,
                GroundTruthRate = s.HasGroundTruth ? m.bodyFrameRate : 0f,
                UserHeight = m.userHeight,
                HasRestOffsets = m.restOffsets != null,
                CreationTimeUnix = m.creationTimeUnix,
                ModelHash = m.modelHash ?? "",
                Licence = m.GetTag(LicenceTag),
                Source = m.GetTag(SourceTag),
                Clip = m.GetTag(ClipTag),
                Dataset = m.GetTag(DatasetTag),
                ReplayProblem = SessionReplay.ValidationError(s),
            };
            summary.Tags.AddRange(m.tags);
            foreach (SessionDamage d in result.Damage) summary.Damage.Add(d.ToString());

            double start = double.PositiveInfinity, end = double.NegativeInfinity;
            foreach (DeviceSample sample in s.samples)
            {
                double t = sample.pose.timestamp;
                if (!double.IsFinite(t)) continue;
                start = Math.Min(start, t);
                end = Math.Max(end, t);
            }
            foreach (double t in s.frameTimes)
            {
                if (!double.IsFinite(t)) continue;
                start = Math.Min(start, t);
                end = Math.Max(end, t);
            }
            if (start > end) start = end = 0;
            summary.StartTime = start;
            summary.EndTime = end;

            int deviceCount = m.devices.Count;
            foreach (DeviceSample sample in s.samples) deviceCount = Math.Max(deviceCount, sample.device + 1);
            var first = new double[deviceCount];
            var last = new double[deviceCount];
            for (int d = 0; d < deviceCount; d++)
            {
                SessionDeviceInfo info = d < m.devices.Count ? m.devices[d] : new SessionDeviceInfo(null, 0f);
                summary.Devices.Add(new DeviceSummary
                {
                    Id = d,
                    Name = string.IsNullOrEmpty(info.name) ? "device " + d : info.name,
                    NominalRate = info.nominalRate,
                });
                first[d] = double.NaN;
                last[d] = double.NaN;
            }
            var lostSince = new double[deviceCount];
            for (int d = 0; d < deviceCount; d++) lostSince[d] = double.NaN;
            foreach (DeviceSample sample in s.samples)
            {
                if (sample.device < 0) continue;
                int d = sample.device;
                double t = sample.pose.timestamp;
                DeviceSummary ds = summary.Devices[d];
                ds.SampleCount++;
                if (!double.IsFinite(t)) continue;
                if (double.IsNaN(first[d])) first[d] = t;
                last[d] = t;
                if (!sample.pose.isTracked)
                {
                    if (double.IsNaN(lostSince[d])) lostSince[d] = t;
                }
                else if (!double.IsNaN(lostSince[d]))
                {
                    ds.Untracked.Add(new TimeRange(lostSince[d], t));
                    lostSince[d] = double.NaN;
                }
            }
            for (int d = 0; d < deviceCount; d++)
            {
                DeviceSummary ds = summary.Devices[d];
                if (!double.IsNaN(lostSince[d])) ds.Untracked.Add(new TimeRange(lostSince[d], Math.Max(lostSince[d], end)));
                double span = last[d] - first[d];
                ds.MeasuredRate = ds.SampleCount > 1 && span > 0 ? (ds.SampleCount - 1) / span : 0.0;
            }
            return summary;
        }

        /// <summary>The lines the importer logs as import warnings: each finding, and why it cannot be replayed.</summary>
        public List<string> ImportWarnings()
        {
            var lines = new List<string>();
            if (IsDamaged)
            {
                lines.Add($"the session is damaged ({Damage.Count} finding(s)); every intact chunk was imported:");
                foreach (string d in Damage) lines.Add("  " + d);
            }
            if (ReplayProblem != null) lines.Add(ReplayProblem);
            return lines;
        }
    }
}
