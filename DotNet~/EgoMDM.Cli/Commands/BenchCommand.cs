using System;
using System.Diagnostics;
using System.Globalization;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>
    /// `egomdm bench`: per-frame latency of the whole pipeline on one thread, split by stage, and managed bytes
    /// allocated per frame in steady state. Devices follow a synthetic walk at 60 Hz so every frame runs exactly
    /// one tick per avatar; each avatar has its own tracker and model instance, as in a game.
    /// </summary>
    public static class BenchCommand
    {
        public const string Usage =
            "usage: egomdm bench [--steps K] [--avatars N] [--frames F] [--warmup W] [--json] [--model DIR]\n\n" +
            "Measures one thread running N avatars: per-frame latency p50/p90/p99 of the whole pipeline and of its\n" +
            "stages (recurrent step, denoiser x K, decode + IK), and managed bytes allocated per frame.\n\n" +
            "  --avatars N     avatars updated each frame (default 1)\n" +
            "  --frames F      measured frames (default 1200 = 20 s at 60 Hz)\n" +
            "  --warmup W      frames run before measuring (default 240)\n" +
            "  --json          print JSON instead of the table\n" +
            TrackerOptions.Help;

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("bench", args, 1, TrackerOptions.With("avatars", "frames", "warmup"), new[] { "json" });
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count != 0) throw CliError.Usage($"bench: unexpected argument '{cl.Positionals[0]}'.\n" + Usage);
            TrackerOptions opt = TrackerOptions.From("bench", cl);
            int avatars = cl.Int("bench", "avatars", 1, 1, 256);
            int frames = cl.Int("bench", "frames", 1200, 10, 1_000_000);
            int warmup = cl.Int("bench", "warmup", 240, 0, 1_000_000);

            var models = new OnnxMotionModel[avatars];
            var trackers = new BodyTracker[avatars];
            try
            {
                for (int a = 0; a < avatars; a++)
                {
                    models[a] = ModelLoader.Load(opt.Model);
                    trackers[a] = opt.CreateTracker(models[a]);
                }
                var total = new double[frames];
                var encoder = new double[frames];
                var denoiser = new double[frames];
                var decode = new double[frames];
                var poses = new BodyPose[avatars];
                int frame = 0;
                for (int i = 0; i < warmup; i++) Frame(trackers, poses, frame++, null);
                int gen0 = GC.CollectionCount(0);
                long before = GC.GetAllocatedBytesForCurrentThread();
                var split = new double[3];
                for (int i = 0; i < frames; i++)
                {
                    long t0 = Stopwatch.GetTimestamp();
                    Frame(trackers, poses, frame++, split);
                    total[i] = Ms(Stopwatch.GetTimestamp() - t0);
                    encoder[i] = split[0]; denoiser[i] = split[1]; decode[i] = split[2];
                }
                long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
                int collections = GC.CollectionCount(0) - gen0;
                double bytesPerFrame = allocated / (double)frames;
                int k = opt.EffectiveSteps(models[0]);
                if (cl.Flag("json"))
                {
                    Console.Out.WriteLine(FormattableString.Invariant(
                        $"{{\"avatars\": {avatars}, \"steps\": {k}, \"frames\": {frames}, \"threads\": 1, \"bytes_per_frame\": {bytesPerFrame:0.###}, \"gen0_collections\": {collections}, ") +
                        Stage("total", total) + ", " + Stage("recurrent", encoder) + ", " + Stage("denoiser", denoiser) + ", " +
                        Stage("decode_ik", decode) + "}");
                }
                else
                {
                    var table = new Table().Border(TableBorder.Rounded);
                    table.Title = new TableTitle($"egomdm bench: {avatars} avatar(s), K = {k}, one thread, {frames} frames");
                    table.AddColumn("stage (ms per frame)");
                    foreach (string h in new[] { "p50", "p90", "p99", "mean", "max" }) table.AddColumn(new TableColumn(h).RightAligned());
                    AddRow(table, "recurrent step", encoder);
                    AddRow(table, $"denoiser x {k}", denoiser);
                    AddRow(table, "decode + IK (+ signals)", decode);
                    AddRow(table, "[bold]whole frame[/]", total);
                    table.Caption = new TableTitle(FormattableString.Invariant(
                        $"managed allocation {bytesPerFrame:0.##} bytes/frame, {collections} gen-0 GCs; {Environment.ProcessorCount} cores, {RuntimeLabel()}"));
                    Terminal.Out().Write(table);
                }
                return ExitCode.Ok;
            }
            finally
            {
                foreach (OnnxMotionModel m in models) m?.Dispose();
            }
        }

        static string RuntimeLabel() => System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription;

        static double Ms(long ticks) => ticks * 1000.0 / Stopwatch.Frequency;

        // One 60 Hz frame: each avatar gets this frame's three samples, runs its tick and samples its display pose.
        static void Frame(BodyTracker[] trackers, BodyPose[] poses, int frame, double[] split)
        {
            double t = frame / 60.0;
            double enc = 0, den = 0, dec = 0;
            for (int a = 0; a < trackers.Length; a++)
            {
                BodyTracker tr = trackers[a];
                float phase = 0.7f * a;
                float s = (float)Math.Sin(1.3 * t + phase), c = (float)Math.Cos(1.3 * t + phase);
                var head = new Vec3(0.4f * s + 2f * a, 1.65f + 0.03f * c, 0.6f * (float)t);
                Quat yaw = Quat.YawRotation(0.3f * s);
                tr.AddSample(Device.Head, new DevicePose(head, yaw, true, t));
                tr.AddSample(Device.LeftController, new DevicePose(head + yaw * new Vec3(-0.25f, -0.45f + 0.2f * s, 0.3f), yaw, true, t));
                tr.AddSample(Device.RightController, new DevicePose(head + yaw * new Vec3(0.25f, -0.45f - 0.2f * s, 0.3f), yaw, true, t));
                tr.Update(t);
                tr.Sample(t - 1.0 / 60.0, ref poses[a]);
                TickTimings tt = tr.LastTimings;
                enc += Ms(tt.encoder);
                den += Ms(tt.denoiser);
                dec += Ms(tt.decode + tt.signals);
            }
            if (split != null) { split[0] = enc; split[1] = den; split[2] = dec; }
        }

        static double Percentile(double[] sorted, double p)
        {
            double rank = p / 100.0 * (sorted.Length - 1);
            int lo = (int)Math.Floor(rank), hi = Math.Min(lo + 1, sorted.Length - 1);
            return sorted[lo] + (sorted[hi] - sorted[lo]) * (rank - lo);
        }

        static double[] Sorted(double[] v)
        {
            var s = (double[])v.Clone();
            Array.Sort(s);
            return s;
        }

        static double Mean(double[] v)
        {
            double sum = 0;
            foreach (double x in v) sum += x;
            return sum / v.Length;
        }

        static void AddRow(Table table, string name, double[] values)
        {
            double[] s = Sorted(values);
            table.AddRow(name, F(Percentile(s, 50)), F(Percentile(s, 90)), F(Percentile(s, 99)), F(Mean(values)), F(s[s.Length - 1]));
        }

        static string F(double v) => v.ToString("0.000", CultureInfo.InvariantCulture);

        static string Stage(string name, double[] values)
        {
            double[] s = Sorted(values);
            return FormattableString.Invariant(
                $"\"{name}_ms\": {{\"p50\": {Percentile(s, 50):0.0000}, \"p90\": {Percentile(s, 90):0.0000}, \"p99\": {Percentile(s, 99):0.0000}, \"mean\": {Mean(values):0.0000}, \"max\": {s[s.Length - 1]:0.0000}}}");
        }
    }
}
