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
            if (args.Length >= 3 && args[0] == "record-live")
            {
                // The recorder component's path and settings (LiveRecording on SessionRecorderSettings.Default):
                // what its interval flushes made durable must survive the kill.
                LiveRecording rec = LiveRecording.Start(args[1], args[2], BodyShape.Default, 1.7f, LiveProfile, 1.7e9, SessionRecorderSettings.Default);
                for (int i = 0; i < LiveFrames; i++)
                {
                    rec.AddReadings(LiveReadings(i));
                    rec.AddPose(LiveTime(i), LivePose(i));
                    if (i % 16 == 0) Thread.Sleep(1);
                }
                Console.Out.WriteLine("recorded " + rec.Recorder.Path);
                Console.Out.Flush();
                Thread.Sleep(Timeout.Infinite);
                return 0;
            }
            Console.Error.WriteLine("usage: write-bvh PATH FRAMES | write-session PATH CHUNKS | record-live FOLDER NAME");
            return 1;
        }

        public const int SamplesPerChunk = 4;

        /// <summary>The live recording's frames (72 Hz, 4.7 s of the devices' clock) and controller profile.</summary>
        public const int LiveFrames = 340;
        public const ControllerProfile LiveProfile = ControllerProfile.MetaQuestTouch;

        public static double LiveTime(int i) => 10.0 + i / 72.0;

        /// <summary>Frame i's readings of the live recording (the left controller lost on frames 100..139).</summary>
        public static DeviceReading[] LiveReadings(int i)
        {
            var head = new Vec3(0.003f * i, 1.6f, -0.002f * i);
            var frame = new DeviceReading[3];
            for (int d = 0; d < 3; d++)
            {
                bool tracked = !(d == 1 && i >= 100 && i < 140);
                frame[d] = new DeviceReading
                {
                    connected = true, isTracked = tracked,
                    trackingState = tracked ? DeviceTrackingFlags.PositionAndRotation : DeviceTrackingFlags.Rotation,
                    position = d == 0 ? head : head + new Vec3(d == 1 ? -0.3f : 0.3f, -0.5f, 0.2f),
                    rotation = Quat.AxisAngle(Vec3.UnitY, 0.01f * i + d), timestamp = LiveTime(i),
                };
            }
            return frame;
        }

        public static BodyPose LivePose(int i) => BodyPose.Rest(BodyShape.Default, new Vec3(0.003f * i, 0.95f, -0.002f * i));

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
