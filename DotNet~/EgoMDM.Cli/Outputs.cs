using System;
using System.IO;
using System.Text;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>
    /// What a reconstruction leaves on disk: the BVH of the prediction, the ground truth's BVH, the PNG filmstrip
    /// and JSON reports. Every file is replaced whole or not at all (<see cref="AtomicFile"/>), and none replaces
    /// a recorded session (<see cref="OutputPaths"/>).
    /// </summary>
    public static class Outputs
    {
        public static void WriteBvh(string path, Reconstruction rec)
        {
            OutputPaths.RefuseOverwritingRecording(path, "a BVH");
            Guard(path, () =>
            {
                CreateFolder(path);
                BvhWriter.WriteFile(path, rec.Shape, rec.Roots, rec.LocalRotations);
            });
        }

        /// <summary>The ground truth of a session as BVH (demo's NAME.truth.bvh).</summary>
        public static void WriteGroundTruthBvh(string path, Session session)
        {
            OutputPaths.RefuseOverwritingRecording(path, "a BVH");
            Guard(path, () =>
            {
                CreateFolder(path);
                BvhWriter.WriteGroundTruthFile(path, session);
            });
        }

        /// <summary>A text report (metrics.json), UTF-8 without BOM.</summary>
        public static void WriteText(string path, string text)
        {
            OutputPaths.RefuseOverwritingRecording(path, "a report");
            Guard(path, () =>
            {
                CreateFolder(path);
                byte[] bytes = new UTF8Encoding(false).GetBytes(text);
                using (AtomicFile file = AtomicFile.Create(path))
                {
                    file.Stream.Write(bytes, 0, bytes.Length);
                    file.Commit();
                }
            });
        }

        public static void WriteFilmstrip(string path, Reconstruction rec, Session session, string title)
        {
            OutputPaths.RefuseOverwritingRecording(path, "a PNG");
            int n = rec.Frames;
            var pred = new Vec3[n][];
            var truth = rec.HasGroundTruth ? new Vec3[n][] : null;
            var devices = new Vec3[n][];
            var tracked = new bool[n][];
            for (int f = 0; f < n; f++)
            {
                pred[f] = new Vec3[Skeleton.JointCount];
                System.Array.Copy(rec.Joints, f * Skeleton.JointCount, pred[f], 0, Skeleton.JointCount);
                if (truth != null) truth[f] = session.JointPositionsOf(f).ToArray();
                devices[f] = new[] { rec.Devices[3 * f], rec.Devices[3 * f + 1], rec.Devices[3 * f + 2] };
                tracked[f] = new[] { rec.DeviceTracked[3 * f], rec.DeviceTracked[3 * f + 1], rec.DeviceTracked[3 * f + 2] };
            }
            // Seen from in front of the user's first heading, whatever way they face in the world.
            Quat heading = CanonicalFrame.FromHmd(Vec3.Zero, rec.FirstHeadRotation).rotation * Quat.YawRotation(System.MathF.PI);
            Guard(path, () => Filmstrip.Write(path, title, pred, truth, devices, tracked, heading));
        }

        static void CreateFolder(string path) => Directory.CreateDirectory(Path.GetDirectoryName(Path.GetFullPath(path)));

        static void Guard(string path, Action write)
        {
            try
            {
                write();
            }
            catch (IOException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}); any earlier file there is unchanged.");
            }
            catch (UnauthorizedAccessException e)
            {
                throw CliError.Input($"{path}: cannot write ({e.Message}); any earlier file there is unchanged.");
            }
        }
    }

    /// <summary>Checks on output paths that keep a command from destroying its own input.</summary>
    public static class OutputPaths
    {
        /// <summary>
        /// Refuses (usage error) an output path that names one of the inputs, e.g. <c>reconstruct S.egosession
        /// --out S.egosession</c>, which would replace the recording with BVH text. Paths are compared in full
        /// (relative, "..", case on Windows and macOS); a null or empty output passes. Commands call it right
        /// after parsing, before any work.
        /// </summary>
        public static void RefuseOverwritingInput(string option, string output, params string[] inputs)
        {
            if (string.IsNullOrEmpty(output) || inputs == null) return;
            string outFull = Full(output);
            foreach (string input in inputs)
            {
                if (string.IsNullOrEmpty(input)) continue;
                if (string.Equals(outFull, Full(input), PathComparison))
                    throw CliError.Usage($"{option} {output} is also an input ({input}): refusing to overwrite it; choose another output file.");
            }
        }

        /// <summary>
        /// Refuses (usage error) to replace an existing recorded session (a file starting with the session magic)
        /// with another kind of output: no output of this tool is a session, so that is always a mistaken path.
        /// The output writers call it themselves.
        /// </summary>
        public static void RefuseOverwritingRecording(string output, string what)
        {
            if (!IsRecordedSession(output)) return;
            throw CliError.Usage($"{output} is a recorded session: refusing to replace it with {what}; choose another output file.");
        }

        static bool IsRecordedSession(string path)
        {
            try
            {
                if (!File.Exists(path)) return false;
                byte[] magic = SessionFormat.Magic;
                var head = new byte[magic.Length];
                using (var f = new FileStream(path, FileMode.Open, FileAccess.Read, FileShare.ReadWrite))
                {
                    int read = 0, n;
                    while (read < head.Length && (n = f.Read(head, read, head.Length - read)) > 0) read += n;
                    if (read < head.Length) return false;
                }
                return ((ReadOnlySpan<byte>)head).SequenceEqual(magic);
            }
            catch (IOException) { return false; }
            catch (UnauthorizedAccessException) { return false; }
        }

        static string Full(string path) => Path.GetFullPath(path).TrimEnd(Path.DirectorySeparatorChar, Path.AltDirectorySeparatorChar);

        static StringComparison PathComparison =>
            OperatingSystem.IsWindows() || OperatingSystem.IsMacOS() ? StringComparison.OrdinalIgnoreCase : StringComparison.Ordinal;
    }
}
