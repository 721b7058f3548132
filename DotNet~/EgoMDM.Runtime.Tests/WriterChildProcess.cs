using System;
using System.Diagnostics;
using System.IO;
using System.Threading;
using EgoMDM.Core;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The test assembly run as a program (<c>dotnet EgoMDM.Runtime.Tests.dll VERB ...</c>, its own entry point, see
    /// the csproj's GenerateProgramFile): a writer that the kill tests start, watch and kill mid-write.
    /// <c>write-bvh PATH FRAMES</c> writes a large BVH with BvhWriter.WriteFile; <c>write-session PATH</c> records
    /// samples slowly through SessionWriter on a FileStream, printing "chunks N" after each chunk it completed.
    /// </summary>
    public static class WriterChildProcess
    {
        public static int Main(string[] args)
        {
            if (args.Length >= 3 && args[0] == "write-bvh")
            {
                int frames = int.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture);
                var roots = new Vec3[frames];
                var rotations = new Quat[frames * Skeleton.JointCount];
                for (int f = 0; f < frames; f++)
                {
                    roots[f] = new Vec3(0.001f * f, 0.95f, 0.002f * f);
                    for (int j = 0; j < Skeleton.JointCount; j++) rotations[f * Skeleton.JointCount + j] = Quat.AxisAngle(Vec3.UnitY, 0.001f * (f + j));
                }
                Console.Out.WriteLine("writing");
                Console.Out.Flush();
                BvhWriter.WriteFile(args[1], BodyShape.Default, roots, rotations);
                Console.Out.WriteLine("done");
                return 0;
            }
            if (args.Length >= 3 && args[0] == "write-session")
            {
                int chunks = int.Parse(args[2], System.Globalization.CultureInfo.InvariantCulture);
                var stream = new FileStream(args[1], FileMode.CreateNew, FileAccess.Write, FileShare.Read);
                var writer = new SessionWriter(stream, SessionMetadata.ForHeadAndControllers(72f), SamplesPerChunk, 2);
                // The chunks, then two samples that are still only in the writer's memory: then wait to be killed.
                for (int i = 0; i < chunks * SamplesPerChunk + 2; i++)
                {
                    DeviceSample s = Sample(i);
                    writer.AppendSample(s.device, s.pose);
                    if (i % SamplesPerChunk == 0) Thread.Sleep(1);
                }
                Console.Out.WriteLine("chunks " + chunks);
                Console.Out.Flush();
                Thread.Sleep(Timeout.Infinite);
                return 0;
            }
            Console.Error.WriteLine("usage: write-bvh PATH FRAMES | write-session PATH CHUNKS");
            return 1;
        }

        public const int SamplesPerChunk = 4;

        /// <summary>Sample i of the child's recording, so the parent knows what every recovered sample must be.</summary>
        public static DeviceSample Sample(int i) =>
            new DeviceSample(i % 3, new DevicePose(new Vec3(i / 8f, 1.5f, -i / 16f), Quat.Identity, i % 5 != 0, i / 216.0));

        /// <summary>Starts the test assembly as a program with these arguments, stdout redirected (stderr inherited, so it can never block).</summary>
        public static Process Start(params string[] args)
        {
            string host = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH");
            if (string.IsNullOrEmpty(host) || !File.Exists(host)) host = "dotnet";
            var psi = new ProcessStartInfo(host)
            {
                RedirectStandardOutput = true,
                UseShellExecute = false,
            };
            psi.ArgumentList.Add(typeof(WriterChildProcess).Assembly.Location);
            foreach (string a in args) psi.ArgumentList.Add(a);
            return Process.Start(psi);
        }
    }
}
