using System;
using System.Collections.Generic;
using System.Globalization;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>
    /// `egomdm netsim PATH...`: remote players rebuilt from streamed device poses. Each session is reconstructed
    /// locally (the tracker fed directly) and then again through the network path (sender, seeded lossy channel,
    /// receiver, tracker) under every loss and jitter condition; one table compares the remote body with the ground
    /// truth and with the local body.
    /// </summary>
    public static class NetSimCommand
    {
        public const string Usage =
            "usage: egomdm netsim PATH... [--loss 0,5,20] [--jitter 0,50,100] [--latency MS] [--duplicate P]\n" +
            "                     [--corruption P] [--fixed-delay MS] [options]\n\n" +
            "Streams every session (files, or folders searched for *.egosession) as a remote player's messages through\n" +
            "a seeded lossy channel, rebuilds the body on the receiving side and prints, per condition, the remote body's\n" +
            "MPJPE against the ground truth and against the local reconstruction, its delay, and the stream's figures.\n\n" +
            "  --loss LIST       message loss in percent, comma-separated (default 0,5,20)\n" +
            "  --jitter LIST     extra one-way delay, uniform in [0, J] ms, comma-separated (default 0,50,100);\n" +
            "                    beyond a frame's interval it reorders\n" +
            "  --latency MS      fixed one-way delay (default 30)\n" +
            "  --duplicate P     share of messages delivered twice, percent (default 0)\n" +
            "  --corruption P    share of messages with a flipped bit, percent (default 0)\n" +
            "  --fixed-delay MS  a fixed playback delay instead of the adaptive one\n" +
            TrackerOptions.Help;

        sealed class Condition
        {
            public double Loss, Jitter;
            public readonly MetricAccumulator VsTruth = new MetricAccumulator();
            public readonly MetricAccumulator VsLocal = new MetricAccumulator();
            public long Frames, NotStarted, Unplayed, Messages, Bytes, Reads, Sent, Lost, Reordered;
            public double Seconds, LagSum;
            public RemotePlayerCounters Receiver;
        }

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("netsim", args, 1,
                TrackerOptions.With("loss", "jitter", "latency", "duplicate", "corruption", "fixed-delay"), Array.Empty<string>());
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count == 0) throw CliError.Usage("netsim: give at least one session file or folder.\n" + Usage);
            TrackerOptions opt = TrackerOptions.From("netsim", cl);
            double[] losses = List(cl, "loss", "0,5,20", 0, 100);
            double[] jitters = List(cl, "jitter", "0,50,100", 0, 1000);
            double latency = cl.Float("netsim", "latency", 30f, 0f, 1000f) / 1000.0;
            double duplicate = cl.Float("netsim", "duplicate", 0f, 0f, 100f) / 100.0;
            double corruption = cl.Float("netsim", "corruption", 0f, 0f, 100f) / 100.0;
            RemotePlayerReceiverSettings receiverSettings = RemotePlayerReceiverSettings.Default;
            if (cl.String("fixed-delay") != null)
            {
                receiverSettings.adaptiveDelay = false;
                receiverSettings.playbackDelay = cl.Float("netsim", "fixed-delay", 100f, 0f, 2000f) / 1000.0;
            }
            List<string> files = SessionFiles.Expand(cl.Positionals);
            using OnnxMotionModel model = ModelLoader.Load(opt.Model);
            BodyTracker tracker = opt.CreateTracker(model);

            var conditions = new List<Condition>();
            foreach (double l in losses)
                foreach (double j in jitters)
                    conditions.Add(new Condition { Loss = l / 100.0, Jitter = j / 1000.0 });
            var local = new MetricAccumulator();
            var failures = new SessionFailures();
            int sessions = 0;
            for (int index = 0; index < files.Count; index++)
            {
                string file = files[index];
                Console.Error.WriteLine($"[{index + 1}/{files.Count}] {file}");
                ulong seed = opt.Seed + (ulong)index;
                SessionReadResult read;
                try { read = SessionFiles.Read(file); }
                catch (CliError e) when (e.Code == ExitCode.Input) { failures.Add(file, e); continue; }
                Session session = read.Session;
                string name = SessionFiles.NameOf(file);
                if (!session.HasGroundTruth)
                {
                    Console.Error.WriteLine($"skipped {file}: no ground truth to compare with.");
                    continue;
                }
                Reconstruction rec;
                try { rec = SessionReconstructor.Run(name, session, tracker, MaskingMode.None, seed, local); }
                catch (CliError e) when (e.Code == ExitCode.Input) { failures.Add(file, e); continue; }
                sessions++;
                for (int c = 0; c < conditions.Count; c++)
                {
                    Condition cond = conditions[c];
                    var channel = new LossyChannelSettings
                    {
                        loss = cond.Loss, latency = latency, jitter = cond.Jitter, duplicate = duplicate, corruption = corruption,
                    };
                    NetworkReplayResult r = NetworkReplay.Run(name, session, tracker, channel, seed * 1000 + (ulong)c, receiverSettings, seed);
                    cond.VsTruth.BeginSequence();
                    cond.VsLocal.BeginSequence();
                    for (int f = r.FirstFrame; f < r.Frames; f++)
                    {
                        ReadOnlySpan<Vec3> remote = r.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount);
                        cond.VsTruth.Add(remote, session.JointPositionsOf(f));
                        cond.VsLocal.Add(remote, rec.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                    }
                    cond.Frames += r.Frames;
                    cond.NotStarted += r.FirstFrame;
                    cond.Unplayed += r.UnplayedFrames;
                    cond.Messages += r.Messages;
                    cond.Bytes += r.Bytes;
                    cond.Seconds += r.Seconds;
                    cond.Reads += r.Reads;
                    cond.LagSum += r.MeanLag * r.Reads;
                    cond.Sent += r.Messages;
                    cond.Lost += r.ChannelLost;
                    cond.Reordered += r.ChannelReordered;
                    cond.Receiver = Add(cond.Receiver, r.Receiver);
                }
            }
            if (sessions == 0)
            {
                if (failures.Count > 0) return failures.Report(Console.Error, "netsim", files.Count);
                throw CliError.Input("netsim: none of the sessions has ground truth (BODY frames); nothing to compare.");
            }

            IAnsiConsole console = Terminal.Out();
            int k = opt.EffectiveSteps(model);
            var table = new Table().Border(TableBorder.Rounded);
            table.Title = new TableTitle($"Remote players, EgoMDM K = {k}, {sessions} session(s), latency {latency * 1000:0} ms, "
                + (receiverSettings.adaptiveDelay ? "adaptive playback delay" : $"fixed playback delay {receiverSettings.playbackDelay * 1000:0} ms"));
            table.AddColumn("stream");
            foreach (string h in new[] { "loss %", "jitter ms", "MPJPE", "vs local", "HPE", "Jitter", "delay ms", "late %", "reordered %", "extrap. %", "gap %", "B/frame", "KB/s" })
                table.AddColumn(new TableColumn(h).RightAligned());
            MetricResults lr = local.Result();
            table.AddRow("local", "-", "-", F2(lr.mpjpe), "0", F2(lr.hpe), F1(lr.jitter), "-", "-", "-", "-", "-", "-", "-");
            foreach (Condition c in conditions)
            {
                MetricResults t = c.VsTruth.Result(), v = c.VsLocal.Result();
                RemotePlayerCounters rc = c.Receiver;
                double reads = Math.Max(1, c.Reads);
                table.AddRow("network", F1(c.Loss * 100), F1(c.Jitter * 1000), F2(t.mpjpe), F2(v.mpjpe), F2(t.hpe), F1(t.jitter),
                    F1(c.LagSum / reads * 1000), F1(100.0 * rc.late / Math.Max(1, c.Sent)), F1(100.0 * c.Reordered / Math.Max(1, c.Sent)),
                    F1(100.0 * rc.extrapolatedReads / reads), F1(100.0 * rc.gapReads / reads),
                    F1((double)c.Bytes / Math.Max(1, c.Messages)), F2(c.Bytes / Math.Max(1e-9, c.Seconds) / 1000.0));
            }
            table.Caption = new TableTitle("cm (Jitter 10^2 m/s^3); vs local: MPJPE between the remote and the local body; delay: how far the remote body runs behind the sender;\n"
                + "late, reordered: % of messages sent; extrap., gap: % of the receiver's reads past the newest frame, within and beyond 100 ms; B/frame, KB/s: all messages, body included");
            console.Write(table);
            long unplayed = 0, notStarted = 0, frames = 0;
            foreach (Condition c in conditions) { unplayed += c.Unplayed; notStarted += c.NotStarted; frames += c.Frames; }
            Console.Out.WriteLine($"{frames} frames over all conditions; {notStarted} at the start of a session came before the stream's first head frame (lost or late) and are not compared; {unplayed} had no tick of their own and repeat the pose before them.");
            return failures.Report(Console.Error, "netsim", files.Count);
        }

        static RemotePlayerCounters Add(RemotePlayerCounters a, RemotePlayerCounters b)
        {
            a.received += b.received; a.acceptedFrames += b.acceptedFrames; a.acceptedBodies += b.acceptedBodies; a.bodyChanges += b.bodyChanges;
            a.truncated += b.truncated; a.oversized += b.oversized; a.wrongVersion += b.wrongVersion; a.unknownKind += b.unknownKind;
            a.badChecksum += b.badChecksum; a.invalidValue += b.invalidValue; a.duplicates += b.duplicates; a.late += b.late;
            a.timeOutOfRange += b.timeOutOfRange; a.overflow += b.overflow; a.resyncs += b.resyncs;
            a.interpolatedReads += b.interpolatedReads; a.extrapolatedReads += b.extrapolatedReads; a.gapReads += b.gapReads;
            return a;
        }

        static double[] List(CommandLine cl, string name, string fallback, double min, double max)
        {
            string v = cl.String(name, fallback);
            string[] parts = v.Split(',');
            var values = new double[parts.Length];
            for (int i = 0; i < parts.Length; i++)
            {
                if (!double.TryParse(parts[i].Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out double x) || !(x >= min && x <= max))
                    throw CliError.Usage($"netsim: --{name} takes comma-separated numbers between {min} and {max}, got '{v}'.");
                values[i] = x;
            }
            return values;
        }

        static string F1(double v) => double.IsNaN(v) ? "-" : v.ToString("0.0", CultureInfo.InvariantCulture);
        static string F2(double v) => double.IsNaN(v) ? "-" : v.ToString("0.00", CultureInfo.InvariantCulture);
    }
}
