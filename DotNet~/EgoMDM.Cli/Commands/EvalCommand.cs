using System;
using System.Collections.Generic;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>`egomdm eval PATH...`: the seed's metrics over recorded sessions with ground truth.</summary>
    public static class EvalCommand
    {
        public const string Usage =
            "usage: egomdm eval PATH... [--masking none|seed|left|right|both] [--json] [options]\n\n" +
            "Reconstructs every session (files, or folders searched for *.egosession) and prints the seed's metrics\n" +
            "(MPJPE, UPE, LPE, HPE, RPE, MPJVE, Jitter, Skate, Ground, HPE-masked) per session and over all.\n\n" +
            "  --masking MODE  controller positions hidden from the model: none (default), seed (the synthetic\n" +
            "                  generator of signals.md, seeded by --seed), left, right or both throughout\n" +
            "  --json          print JSON on stdout instead of the table (progress stays on stderr)\n" +
            TrackerOptions.Help;

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("eval", args, 1, TrackerOptions.With("masking"), new[] { "json" });
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count == 0) throw CliError.Usage("eval: give at least one session file or folder.\n" + Usage);
            MaskingMode masking = ControllerMasking.Parse(cl.String("masking", "none"));
            TrackerOptions opt = TrackerOptions.From("eval", cl);
            bool json = cl.Flag("json");
            List<string> files = SessionFiles.Expand(cl.Positionals);
            using OnnxMotionModel model = ModelLoader.Load(opt.Model);
            BodyTracker tracker = opt.CreateTracker(model);
            // With the output filter on, each session is also reconstructed without it (same seed: what --filter off
            // gives) to measure the latency the filter adds.
            BodyTracker unfiltered = null;
            TrajectoryLag lag = null;
            if (opt.Filter.enabled)
            {
                BodyTrackerSettings plain = opt.CreateSettings(model);
                plain.ik.outputFilter.enabled = false;
                unfiltered = new BodyTracker(model, model, model.Info, plain);
                lag = new TrajectoryLag();
            }

            var rows = new List<MetricsReport.Row>();
            var overall = new MetricAccumulator();
            var totals = new TrackerCounters();
            var perSession = new MetricAccumulator();
            var failures = new SessionFailures();
            int skipped = 0;
            int index = 0;
            void EvaluateOne(string file)
            {
                ulong seed = opt.Seed + (ulong)index++;
                SessionReadResult read;
                try { read = SessionFiles.Read(file); }
                catch (CliError e) when (e.Code == ExitCode.Input) { failures.Add(file, e); return; }
                if (!read.Session.HasGroundTruth)
                {
                    Console.Error.WriteLine($"skipped {file}: no ground truth to compare with.");
                    skipped++;
                    return;
                }
                perSession.Clear();
                // Overall numbers are means over all terms of all sessions (not of per-session means). A session
                // refused by the replay is refused before it adds anything to them.
                Reconstruction rec;
                try { rec = SessionReconstructor.Run(SessionFiles.NameOf(file), read.Session, tracker, masking, seed, perSession, overall); }
                catch (CliError e) when (e.Code == ExitCode.Input) { failures.Add(file, e); return; }
                rows.Add(new MetricsReport.Row
                {
                    Name = rec.Name, Metrics = perSession.Result(), GroundTruth = perSession.GroundTruthResult(), Counters = rec.Counters,
                });
                if (unfiltered != null)
                {
                    Reconstruction plain = SessionReconstructor.Run(rec.Name, read.Session, unfiltered, masking, seed);
                    lag.Add(rec.Joints, plain.Joints, Math.Min(rec.Frames, plain.Frames), Skeleton.JointCount);
                }
                totals = MetricsReport.Sum(totals, rec.Counters);
            }

            IAnsiConsole err = Terminal.Error();
            if (!Console.IsErrorRedirected)
            {
                err.Progress().AutoClear(true).Columns(new TaskDescriptionColumn(), new ProgressBarColumn(), new PercentageColumn(), new RemainingTimeColumn())
                    .Start(ctx =>
                    {
                        ProgressTask task = ctx.AddTask("evaluating", true, files.Count);
                        foreach (string file in files)
                        {
                            task.Description = Markup.Escape(SessionFiles.NameOf(file));
                            EvaluateOne(file);
                            task.Increment(1);
                        }
                    });
            }
            else
            {
                for (int i = 0; i < files.Count; i++)
                {
                    Console.Error.WriteLine($"[{i + 1}/{files.Count}] {files[i]}");
                    EvaluateOne(files[i]);
                }
            }
            if (rows.Count == 0)
            {
                if (failures.Count > 0) return failures.Report(Console.Error, "eval", files.Count);
                throw CliError.Input("eval: none of the sessions has ground truth (BODY frames); nothing to evaluate.");
            }
            var all = new MetricsReport.Row { Name = "all", Metrics = overall.Result(), GroundTruth = overall.GroundTruthResult(), Counters = totals };
            double lagFrames = lag != null ? lag.BestLagFrames() : double.NaN;
            int k = opt.EffectiveSteps(model);
            if (json)
                Console.Out.WriteLine(MetricsReport.Json(rows, all, model.Folder, k, ControllerMasking.Name(masking), opt.Seed, opt.FootPlant, opt.LegSoftness, failures.Items, opt.FilterLabel, lagFrames));
            else
            {
                IAnsiConsole console = Terminal.Out();
                string filter = opt.Filter.enabled ? $", filter {opt.FilterLabel} (adds {lagFrames:0.0} frames of lag)" : "";
                console.Write(MetricsReport.Table(rows, all, $"EgoMDM, K = {k}, masking {ControllerMasking.Name(masking)}, {rows.Count} session(s){Markup.Escape(filter)}", console.Profile.Width));
                if (skipped > 0) Console.Out.WriteLine($"{skipped} session(s) without ground truth skipped.");
            }
            return failures.Report(Console.Error, "eval", files.Count);
        }
    }
}
