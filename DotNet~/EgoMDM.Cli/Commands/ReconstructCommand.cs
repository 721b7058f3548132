using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using EgoMDM.Onnx;
using Spectre.Console;

namespace EgoMDM.Cli
{
    /// <summary>`egomdm reconstruct SESSION --out FILE.bvh`: one session to a BVH (and optionally a PNG filmstrip).</summary>
    public static class ReconstructCommand
    {
        public const string Usage =
            "usage: egomdm reconstruct SESSION.egosession --out FILE.bvh [--png FILE.png] [--masking MODE] [options]\n\n" +
            "Reconstructs the full body of one recorded session and writes it as BVH (60 fps).\n\n" +
            "  --out FILE.bvh  output BVH (required)\n" +
            "  --png FILE.png  also draw a filmstrip (prediction below the ground truth, if recorded)\n" +
            "  --masking MODE  none|seed|left|right|both: hide controller positions (default none)\n" +
            TrackerOptions.Help;

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("reconstruct", args, 1, TrackerOptions.With("out", "png", "masking"), Array.Empty<string>());
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count != 1) throw CliError.Usage("reconstruct: give exactly one SESSION file.\n" + Usage);
            string outPath = cl.String("out");
            if (string.IsNullOrEmpty(outPath)) throw CliError.Usage("reconstruct: --out FILE.bvh is required.");
            MaskingMode masking = ControllerMasking.Parse(cl.String("masking", "none"));
            TrackerOptions opt = TrackerOptions.From("reconstruct", cl);
            string path = cl.Positionals[0];
            string png = cl.String("png");
            var inputs = new List<string> { path };
            inputs.AddRange(OverwriteGuard.ModelFiles(ModelLoader.FolderOf(opt.Model)));
            OverwriteGuard.Check("reconstruct", new[] { ("--out", outPath), ("--png", png) }, inputs);
            if (!File.Exists(path)) throw CliError.Input($"{path}: no such session file.");
            SessionReadResult read = SessionFiles.Read(path);
            using OnnxMotionModel model = ModelLoader.Load(opt.Model);
            BodyTracker tracker = opt.CreateTracker(model);
            var metrics = new MetricAccumulator();
            Reconstruction rec = SessionReconstructor.Run(SessionFiles.NameOf(path), read.Session, tracker, masking, opt.Seed, metrics);
            if (rec.Frames == 0) throw CliError.Input($"{path}: the session has no head samples to reconstruct.");
            Outputs.WriteBvh(outPath, rec);
            Console.Out.WriteLine($"{outPath}: {rec.Frames} frames ({rec.Frames / 60.0:0.00} s), K = {opt.EffectiveSteps(model)}");
            if (!string.IsNullOrEmpty(png))
            {
                Outputs.WriteFilmstrip(png, rec, read.Session, $"{rec.Name}  K={opt.EffectiveSteps(model)}");
                Console.Out.WriteLine($"{png}: filmstrip");
            }
            if (rec.HasGroundTruth)
            {
                MetricResults m = metrics.Result();
                Console.Out.WriteLine(FormattableString.Invariant(
                    $"MPJPE {m.mpjpe:0.00} cm, HPE {m.hpe:0.00} cm, MPJVE {m.mpjve:0.00} cm/s, Jitter {m.jitter:0.00}"));
            }
            return ExitCode.Ok;
        }
    }
}
