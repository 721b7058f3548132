using System;
using System.Collections.Generic;
using System.IO;
using System.Text;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>
    /// `egomdm demo`: the bundled sample sessions through the bundled model; prints the metrics table and writes,
    /// per session, the predicted BVH, the ground-truth BVH and a PNG filmstrip, plus metrics.json.
    /// </summary>
    public static class DemoCommand
    {
        public const string Usage =
            "usage: egomdm demo [--out DIR] [--sessions DIR] [--masking MODE] [options]\n\n" +
            "Reconstructs the bundled sample sessions (Samples~/HeadlessDemo/Sessions) with the bundled model\n" +
            "(Runtime/Models), prints the metrics, and writes NAME.bvh, NAME.truth.bvh, NAME.png and metrics.json.\n\n" +
            "  --out DIR       output folder (default out/demo)\n" +
            "  --sessions DIR  sessions to use instead of the bundled ones\n" +
            "  --masking MODE  none|seed|left|right|both (default none)\n" +
            TrackerOptions.Help;

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("demo", args, 1, TrackerOptions.With("out", "sessions", "masking"), Array.Empty<string>());
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count != 0) throw CliError.Usage($"demo: unexpected argument '{cl.Positionals[0]}'.\n" + Usage);
            TrackerOptions opt = TrackerOptions.From("demo", cl);
            MaskingMode masking = ControllerMasking.Parse(cl.String("masking", "none"));
            string outDir = cl.String("out", Path.Combine("out", "demo"));
            string sessionsDir = cl.String("sessions") ?? PackageLocator.DefaultSessionsFolder();
            if (!Directory.Exists(sessionsDir))
                throw CliError.Input($"{sessionsDir}: sample sessions not found; pass --sessions DIR, or make some: cd Training~ && python3 -m egomdm_train.make_sessions --bvh FILE.bvh --out DIR");
            List<string> files = SessionFiles.Expand(new[] { sessionsDir });
            var planned = new List<(string label, string path)>();
            foreach (string file in files)
                foreach (string suffix in new[] { ".bvh", ".truth.bvh", ".png" })
                    planned.Add(($"the output of {file}", Path.Combine(outDir, SessionFiles.NameOf(file) + suffix)));
            planned.Add(("the metrics", Path.Combine(outDir, "metrics.json")));
            var inputs = new List<string>(files);
            inputs.AddRange(OverwriteGuard.ModelFiles(ModelLoader.FolderOf(opt.Model)));
            OverwriteGuard.Check("demo", planned, inputs);
            using OnnxMotionModel model = ModelLoader.Load(opt.Model);
            BodyTracker tracker = opt.CreateTracker(model);
            int k = opt.EffectiveSteps(model);
            try { Directory.CreateDirectory(outDir); }
            catch (IOException e) { throw CliError.Input($"{outDir}: cannot create ({e.Message})."); }
            catch (UnauthorizedAccessException e) { throw CliError.Input($"{outDir}: cannot create ({e.Message})."); }

            Console.Out.WriteLine($"model {model.Folder} ({model.Info.Mode.ToString().ToLowerInvariant()}, K = {k}), {files.Count} session(s) from {sessionsDir}");
            var rows = new List<MetricsReport.Row>();
            var overall = new MetricAccumulator();
            var perSession = new MetricAccumulator();
            var totals = new TrackerCounters();
            var written = new List<string>();
            var failures = new SessionFailures();
            for (int index = 0; index < files.Count; index++)
            {
                string file = files[index];
                string name = SessionFiles.NameOf(file);
                perSession.Clear();
                var clock = System.Diagnostics.Stopwatch.StartNew();
                SessionReadResult read;
                Reconstruction rec;
                try
                {
                    read = SessionFiles.Read(file);
                    rec = SessionReconstructor.Run(name, read.Session, tracker, masking, opt.Seed + (ulong)index, perSession, overall);
                }
                catch (CliError e) when (e.Code == ExitCode.Input)
                {
                    failures.Add(file, e);
                    continue;
                }
                double seconds = clock.Elapsed.TotalSeconds;
                if (rec.Frames == 0) { Console.Error.WriteLine($"skipped {file}: no head samples."); continue; }
                string bvh = Path.Combine(outDir, name + ".bvh");
                Outputs.WriteBvh(bvh, rec);
                written.Add(bvh);
                if (read.Session.HasGroundTruth)
                {
                    string truth = Path.Combine(outDir, name + ".truth.bvh");
                    Outputs.WriteGroundTruthBvh(truth, read.Session);
                    written.Add(truth);
                    rows.Add(new MetricsReport.Row { Name = name, Metrics = perSession.Result(), GroundTruth = perSession.GroundTruthResult(), Counters = rec.Counters });
                    totals = MetricsReport.Sum(totals, rec.Counters);
                }
                string png = Path.Combine(outDir, name + ".png");
                Outputs.WriteFilmstrip(png, rec, read.Session, $"{name}: EgoMDM (orange) vs ground truth (blue), K={k}; devices green, masked grey");
                written.Add(png);
                Console.Out.WriteLine(FormattableString.Invariant(
                    $"  {name}: {rec.Frames} frames in {seconds:0.00} s ({seconds * 1000.0 / rec.Frames:0.000} ms/frame)"));
            }
            if (rows.Count > 0)
            {
                var all = new MetricsReport.Row { Name = "all", Metrics = overall.Result(), GroundTruth = overall.GroundTruthResult(), Counters = totals };
                IAnsiConsole console = Terminal.Out();
                console.Write(MetricsReport.Table(rows, all, $"EgoMDM demo, K = {k}, masking {ControllerMasking.Name(masking)}", console.Profile.Width));
                string json = Path.Combine(outDir, "metrics.json");
                Outputs.WriteText(json, MetricsReport.Json(rows, all, model.Folder, k, ControllerMasking.Name(masking), opt.Seed, opt.FootPlant, opt.LegSoftness, failures.Items, opt.FilterLabel));
                written.Add(json);
            }
            Console.Out.WriteLine("wrote:");
            foreach (string w in written) Console.Out.WriteLine("  " + w);
            return failures.Report(Console.Error, "demo", files.Count);
        }
    }
}
