using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Text;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>
    /// `egomdm bench`: per-frame latency of the whole pipeline on one thread for N avatars, run both ways in the same
    /// process on the same model, frame by frame in turn: one by one (a tracker per avatar, each tick its own recurrent step and K denoiser
    /// calls of one row) and batched (<see cref="BodyTrackerBatch"/>: one recurrent step and K denoiser calls of N
    /// rows per frame). Per frame and per avatar, median and p99, stage split, managed bytes per frame in steady
    /// state. Devices follow a synthetic walk at 60 Hz so every frame runs exactly one tick per avatar. ONNX Runtime
    /// runs on one intra-op thread (OnnxMotionModel). `--avatars-curve` repeats it for 1, 2, 4, ... avatars and
    /// `--png` plots the curve.
    /// </summary>
    public static class BenchCommand
    {
        public const string Usage =
            "usage: egomdm bench [--avatars N | --avatars-curve [--max-avatars M]] [--png FILE.png] [--steps K]\n" +
            "                    [--frames F] [--warmup W] [--json] [--model DIR]\n\n" +
            "Measures one thread running N avatars, one by one and batched (one recurrent step and K denoiser calls\n" +
            "for all avatars), in the same run: per-frame and per-avatar latency (median, p99), the stages (recurrent\n" +
            "step, denoiser x K, decode + IK) and managed bytes allocated per frame. ONNX Runtime uses one thread.\n\n" +
            "  --avatars N       avatars updated each frame (default 1)\n" +
            "  --avatars-curve   measure 1, 2, 4, ... up to --max-avatars (default 128) avatars\n" +
            "  --png FILE.png    with --avatars-curve: plot milliseconds per frame against avatars\n" +
            "  --ops             with --avatars-curve: also time the two graphs alone per batch size (min and median\n" +
            "                    of 200 calls: what one row costs as the batch grows)\n" +
            "  --frames F        measured frames (default 1200 = 20 s at 60 Hz; 300 per point of a curve)\n" +
            "  --warmup W        frames run before measuring (default 240; 60 per point of a curve)\n" +
            "  --json            print JSON instead of the table\n" +
            TrackerOptions.Help;

        /// <summary>What one mode measured for one avatar count.</summary>
        public sealed class Result
        {
            public string Mode;
            public int Avatars;
            public double[] Total, Cpu, Encoder, Denoiser, Decode;
            public double BytesPerFrame;
            public int Collections;

            public double FrameP50 => Percentile(Sorted(Total), 50);
            public double FrameP99 => Percentile(Sorted(Total), 99);
            /// <summary>Median CPU time of a frame (the thread's own, without waits for a core).</summary>
            public double CpuP50 => Percentile(Sorted(Cpu), 50);
            public double CpuP99 => Percentile(Sorted(Cpu), 99);
        }

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("bench", args, 1, TrackerOptions.With("avatars", "frames", "warmup", "max-avatars", "png"),
                new[] { "json", "avatars-curve", "ops" });
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count != 0) throw CliError.Usage($"bench: unexpected argument '{cl.Positionals[0]}'.\n" + Usage);
            TrackerOptions opt = TrackerOptions.From("bench", cl);
            bool curve = cl.Flag("avatars-curve");
            string png = cl.String("png");
            if (png != null && !curve) throw CliError.Usage("bench: --png plots a curve; add --avatars-curve.\n" + Usage);
            if (curve && cl.String("avatars") != null) throw CliError.Usage("bench: --avatars and --avatars-curve exclude each other.\n" + Usage);
            int avatars = cl.Int("bench", "avatars", 1, 1, 256);
            int maxAvatars = cl.Int("bench", "max-avatars", 128, 1, 256);
            int frames = cl.Int("bench", "frames", curve ? 300 : 1200, 10, 1_000_000);
            int warmup = cl.Int("bench", "warmup", curve ? 60 : 240, 0, 1_000_000);
            if (png != null) OverwriteGuard.Check("bench", new[] { ("--png", png) }, OverwriteGuard.ModelFiles(ModelLoader.FolderOf(opt.Model)));

            using OnnxMotionModel model = ModelLoader.Load(opt.Model);
            int k = opt.EffectiveSteps(model);
            var counts = new List<int>();
            if (curve) for (int n = 1; n <= maxAvatars; n *= 2) counts.Add(n);
            else counts.Add(avatars);
            var results = new List<(Result oneByOne, Result batched)>();
            foreach (int n in counts)
                results.Add(Measure(model, opt, n, frames, warmup));

            if (cl.Flag("json")) Console.Out.WriteLine(Json(results, k, frames, curve));
            else Terminal.Out().Write(curve ? CurveTable(results, k, frames) : StageTable(results[0], k, frames));
            if (curve && cl.Flag("ops") && !cl.Flag("json")) Terminal.Out().Write(OpsTable(model, counts));
            if (png != null)
            {
                BenchPlot.Write(png, results, $"egomdm bench: ms per frame, one thread, K = {k}");
                if (!cl.Flag("json")) Console.Out.WriteLine($"{png}: curve");
            }
            return ExitCode.Ok;
        }

        /// <summary>
        /// Runs <paramref name="avatars"/> avatars both ways, frame by frame in turn (a one-by-one frame, then a
        /// batched one), so that on a shared machine both modes see the same load. The trackers are made before the
        /// warm-up; allocation is counted per mode over the measured frames.
        /// </summary>
        public static (Result oneByOne, Result batched) Measure(OnnxMotionModel model, TrackerOptions opt, int avatars, int frames, int warmup)
        {
            var alone = new BodyTracker[avatars];
            for (int a = 0; a < avatars; a++) alone[a] = opt.CreateTracker(model);
            var batch = new BodyTrackerBatch(model, model.Info, avatars);
            var batched = new BodyTracker[avatars];
            for (int a = 0; a < avatars; a++) batched[a] = batch[batch.Join(opt.CreateSettings(model))];
            Result o = NewResult("one by one", avatars, frames), b = NewResult("batched", avatars, frames);
            var poses = new BodyPose[avatars];
            var split = new double[3];
            int frame = 0;
            for (int i = 0; i < warmup; i++)
            {
                Frame(alone, null, poses, frame, split);
                Frame(batched, batch, poses, frame++, split);
            }
            int gen0 = GC.CollectionCount(0);
            long bytesO = 0, bytesB = 0;
            for (int i = 0; i < frames; i++)
            {
                bytesO += Timed(o, i, alone, null, poses, frame, split);
                bytesB += Timed(b, i, batched, batch, poses, frame++, split);
            }
            o.BytesPerFrame = bytesO / (double)frames;
            b.BytesPerFrame = bytesB / (double)frames;
            o.Collections = b.Collections = GC.CollectionCount(0) - gen0;
            return (o, b);
        }

        static Result NewResult(string mode, int avatars, int frames) => new Result
        {
            Mode = mode, Avatars = avatars,
            Total = new double[frames], Cpu = new double[frames], Encoder = new double[frames], Denoiser = new double[frames], Decode = new double[frames],
        };

        /// <summary>One measured frame into row <paramref name="i"/> of <paramref name="r"/>; returns the bytes it allocated.</summary>
        static long Timed(Result r, int i, BodyTracker[] trackers, BodyTrackerBatch batch, BodyPose[] poses, int frame, double[] split)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            double cpu0 = ThreadCpuClock.NowMs();
            long t0 = Stopwatch.GetTimestamp();
            Frame(trackers, batch, poses, frame, split);
            r.Total[i] = Ms(Stopwatch.GetTimestamp() - t0);
            r.Cpu[i] = ThreadCpuClock.NowMs() - cpu0;
            r.Encoder[i] = split[0]; r.Denoiser[i] = split[1]; r.Decode[i] = split[2];
            return GC.GetAllocatedBytesForCurrentThread() - before;
        }

        static string RuntimeLabel() => System.Runtime.InteropServices.RuntimeInformation.FrameworkDescription;

        static double Ms(long ticks) => ticks * 1000.0 / Stopwatch.Frequency;

        // One 60 Hz frame: each avatar gets this frame's three samples, runs its tick (alone, or all at once in the
        // batch) and samples its display pose.
        static void Frame(BodyTracker[] trackers, BodyTrackerBatch batch, BodyPose[] poses, int frame, double[] split)
        {
            double t = frame / 60.0;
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
                if (batch == null) tr.Update(t);
            }
            batch?.Update(t);
            double enc = 0, den = 0, dec = 0;
            for (int a = 0; a < trackers.Length; a++)
            {
                trackers[a].Sample(t - 1.0 / 60.0, ref poses[a]);
                TickTimings tt = trackers[a].LastTimings;
                enc += Ms(tt.encoder);
                den += Ms(tt.denoiser);
                dec += Ms(tt.decode + tt.signals);
            }
            split[0] = enc; split[1] = den; split[2] = dec;
        }

        static Table StageTable((Result oneByOne, Result batched) r, int k, int frames)
        {
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle($"egomdm bench: {r.batched.Avatars} avatar(s), K = {k}, one thread, {frames} frames");
            table.AddColumn("ms per frame");
            foreach (string h in new[] { "p50", "p90", "p99", "mean", "max" }) table.AddColumn(new TableColumn(h).RightAligned());
            foreach (Result m in new[] { r.oneByOne, r.batched })
            {
                table.AddRow($"[bold]{m.Mode}[/]", "", "", "", "", "");
                AddRow(table, "  recurrent step", m.Encoder);
                AddRow(table, $"  denoiser x {k}", m.Denoiser);
                AddRow(table, "  decode + IK (+ signals)", m.Decode);
                AddRow(table, "  whole frame", m.Total);
                AddRow(table, "  whole frame, CPU time", m.Cpu);
                if (m.Avatars > 1) AddRow(table, "  per avatar", Scaled(m.Total, 1.0 / m.Avatars));
            }
            table.Caption = new TableTitle(FormattableString.Invariant(
                $"managed allocation {r.oneByOne.BytesPerFrame:0.##} (one by one) and {r.batched.BytesPerFrame:0.##} (batched) bytes/frame; {Environment.ProcessorCount} cores, {RuntimeLabel()}"));
            return table;
        }

        static Table CurveTable(List<(Result oneByOne, Result batched)> results, int k, int frames)
        {
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle($"egomdm bench --avatars-curve: K = {k}, one thread, {frames} frames a point");
            foreach (string h in new[] { "avatars", "one by one p50", "p99", "per avatar p50", "CPU p50", "batched p50", "p99", "per avatar p50", "CPU p50", "speed-up", "bytes/frame" })
                table.AddColumn(new TableColumn(h).RightAligned());
            foreach ((Result o, Result b) in results)
                table.AddRow(b.Avatars.ToString(CultureInfo.InvariantCulture), F(o.FrameP50), F(o.FrameP99), F(o.FrameP50 / o.Avatars), F(o.CpuP50),
                    F(b.FrameP50), F(b.FrameP99), F(b.FrameP50 / b.Avatars), F(b.CpuP50), (o.FrameP50 / b.FrameP50).ToString("0.0", CultureInfo.InvariantCulture) + "x",
                    FormattableString.Invariant($"{o.BytesPerFrame:0} / {b.BytesPerFrame:0}"));
            table.Caption = new TableTitle($"ms per frame (wall clock; CPU: the thread's own time); bytes/frame one by one / batched; {Environment.ProcessorCount} cores, {RuntimeLabel()}");
            return table;
        }

        /// <summary>The graphs alone per batch size: microseconds per call and per row (min and median of 200 calls,
        /// the min being what a quiet core gives).</summary>
        static Table OpsTable(OnnxMotionModel model, List<int> counts)
        {
            const int Calls = 200;
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle("the graphs alone: microseconds per call (per row), min and median of 200 calls");
            foreach (string h in new[] { "rows", "recurrent min", "median", "per row (min)", "denoiser min", "median", "per row (min)" })
                table.AddColumn(new TableColumn(h).RightAligned());
            int most = counts[counts.Count - 1];
            var cond = new float[most * model.InputSize];
            var state = new float[most * model.StateSize];
            var next = new float[most * model.StateSize];
            var ctx = new float[most * model.ContextSize];
            var x = new float[most * model.SampleSize];
            var clean = new float[most * model.SampleSize];
            var enc = new double[Calls];
            var den = new double[Calls];
            foreach (int n in counts)
            {
                for (int i = 0; i < 20; i++) { model.StepBatch(n, cond, state, next, ctx); model.DenoiseBatch(n, x, 599, ctx, clean); }
                for (int i = 0; i < Calls; i++)
                {
                    long t0 = Stopwatch.GetTimestamp();
                    model.StepBatch(n, cond, state, next, ctx);
                    long t1 = Stopwatch.GetTimestamp();
                    model.DenoiseBatch(n, x, 599, ctx, clean);
                    long t2 = Stopwatch.GetTimestamp();
                    enc[i] = Ms(t1 - t0) * 1000.0;
                    den[i] = Ms(t2 - t1) * 1000.0;
                }
                double[] e = Sorted(enc), d = Sorted(den);
                table.AddRow(n.ToString(CultureInfo.InvariantCulture), F1(e[0]), F1(Percentile(e, 50)), F1(e[0] / n),
                    F1(d[0]), F1(Percentile(d, 50)), F1(d[0] / n));
            }
            return table;
        }

        static string F1(double v) => v.ToString("0.0", CultureInfo.InvariantCulture);

        static double[] Scaled(double[] v, double f)
        {
            var s = new double[v.Length];
            for (int i = 0; i < v.Length; i++) s[i] = v[i] * f;
            return s;
        }

        static string Json(List<(Result oneByOne, Result batched)> results, int k, int frames, bool curve)
        {
            var sb = new StringBuilder();
            var points = new List<string>();
            foreach ((Result o, Result b) in results) points.Add(PointJson(b, o));
            if (curve)
                return FormattableString.Invariant($"{{\"steps\": {k}, \"frames\": {frames}, \"threads\": 1, \"curve\": [") + string.Join(", ", points) + "]}";
            // The top level is the batched run (the runtime's path), with both modes beside it.
            (Result one, Result batched) = results[0];
            return FormattableString.Invariant($"{{\"avatars\": {batched.Avatars}, \"steps\": {k}, \"frames\": {frames}, \"threads\": 1, ") +
                ModeFields(batched) + ", \"batched\": {" + ModeFields(batched) + "}, \"one_by_one\": {" + ModeFields(one) + "}}";
        }

        static string PointJson(Result b, Result o) =>
            FormattableString.Invariant($"{{\"avatars\": {b.Avatars}, \"batched\": {{") + ModeFields(b) + "}, \"one_by_one\": {" + ModeFields(o) + "}}";

        static string ModeFields(Result m) =>
            FormattableString.Invariant($"\"bytes_per_frame\": {m.BytesPerFrame:0.###}, \"gen0_collections\": {m.Collections}, ") +
            Stage("total", m.Total) + ", " + Stage("cpu", m.Cpu) + ", " + Stage("per_avatar", Scaled(m.Total, 1.0 / m.Avatars)) + ", " + Stage("recurrent", m.Encoder) + ", " +
            Stage("denoiser", m.Denoiser) + ", " + Stage("decode_ik", m.Decode);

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
            if (double.IsNaN(values[0])) return $"\"{name}_ms\": null"; // no thread CPU clock on this platform
            double[] s = Sorted(values);
            return FormattableString.Invariant(
                $"\"{name}_ms\": {{\"p50\": {Percentile(s, 50):0.0000}, \"p90\": {Percentile(s, 90):0.0000}, \"p99\": {Percentile(s, 99):0.0000}, \"mean\": {Mean(values):0.0000}, \"max\": {s[s.Length - 1]:0.0000}}}");
        }
    }
}
