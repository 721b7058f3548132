using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// Tests/Golden/headless_poses.txt, the headless pipeline's poses for the start of a bundled session (written by
    /// DotNet~/EgoMDM.Runtime.Tests/HeadlessPoseGolden.cs, which states the schedule): the golden text format
    /// (<c>key: numbers</c>, '#' comments) with the session and the model's SHA-256 in <c># name: value</c> header lines.
    /// Read here because the play-mode assembly does not see the edit-mode tests' GoldenFile; engine-free, so that
    /// DotNet~/EgoMDM.Runtime.Tests also compiles it and checks it reads what the writer wrote.
    /// </summary>
    sealed class HeadlessPoses
    {
        public const string FileName = "headless_poses.txt";

        public string session, encoderSha256, denoiserSha256;
        public int frames;
        public double timeOffset;
        public float displayDelay;
        /// <summary>Evaluation times, session seconds (add <see cref="timeOffset"/> for the devices' clock).</summary>
        public double[] times;
        /// <summary>frames x 22 joints, tracking space.</summary>
        public Vec3[] joints;

        public Vec3 Joint(int frame, int joint) => joints[frame * Skeleton.JointCount + joint];

        public static HeadlessPoses Load(string path)
        {
            var header = new Dictionary<string, string>(StringComparer.Ordinal);
            var values = new Dictionary<string, double[]>(StringComparer.Ordinal);
            int lineNo = 0;
            foreach (string raw in File.ReadAllLines(path))
            {
                lineNo++;
                string line = raw.Trim();
                if (line.Length == 0) continue;
                bool comment = line[0] == '#';
                if (comment) line = line.Substring(1).Trim();
                int colon = line.IndexOf(':');
                if (comment)
                {
                    // Only "# name: value" lines whose name is one word are header fields; the rest is prose.
                    if (colon > 0 && line.IndexOf(' ') > colon) header[line.Substring(0, colon)] = line.Substring(colon + 1).Trim();
                    continue;
                }
                if (colon <= 0) throw new FormatException($"{path}:{lineNo}: expected 'key: values'");
                string[] parts = line.Substring(colon + 1).Split(new[] { ' ', '\t' }, StringSplitOptions.RemoveEmptyEntries);
                var v = new double[parts.Length];
                for (int i = 0; i < parts.Length; i++) v[i] = double.Parse(parts[i], NumberStyles.Float, CultureInfo.InvariantCulture);
                values[line.Substring(0, colon).Trim()] = v;
            }

            var g = new HeadlessPoses
            {
                session = Field(header, "session", path),
                encoderSha256 = Field(header, "encoder_sha256", path),
                denoiserSha256 = Field(header, "denoiser_sha256", path),
                frames = (int)Numbers(values, "frames", path, 1)[0],
                timeOffset = Numbers(values, "time_offset", path, 1)[0],
                displayDelay = (float)Numbers(values, "display_delay", path, 1)[0],
            };
            g.times = Numbers(values, "times", path, g.frames);
            g.joints = new Vec3[g.frames * Skeleton.JointCount];
            for (int f = 0; f < g.frames; f++)
            {
                double[] j = Numbers(values, "joints_" + f, path, 3 * Skeleton.JointCount);
                for (int k = 0; k < Skeleton.JointCount; k++)
                    g.joints[f * Skeleton.JointCount + k] = new Vec3((float)j[3 * k], (float)j[3 * k + 1], (float)j[3 * k + 2]);
            }
            return g;
        }

        static string Field(Dictionary<string, string> header, string name, string path) =>
            header.TryGetValue(name, out string v) && v.Length > 0 ? v : throw new FormatException($"{path}: no '# {name}:' header line");

        static double[] Numbers(Dictionary<string, double[]> values, string key, string path, int count)
        {
            if (!values.TryGetValue(key, out double[] v)) throw new FormatException($"{path}: no key '{key}'");
            if (v.Length != count) throw new FormatException($"{path}: '{key}' has {v.Length} numbers, not {count}");
            return v;
        }
    }
}
