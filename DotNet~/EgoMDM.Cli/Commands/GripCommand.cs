using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>
    /// `egomdm grip PATH... --out DIR`: copies sessions with the controllers' grip displaced and turned in their own
    /// frame, as a runtime whose grip pose differs from the model's controller frame would report them, optionally
    /// with the matching <see cref="GripToWrist"/> correction applied. Measures what a wrong grip offset costs
    /// (eval the copies) and that the correction undoes it.
    /// </summary>
    public static class GripCommand
    {
        public const string Usage =
            "usage: egomdm grip PATH... --out DIR [--offset X,Y,Z] [--turn DEG] [--axis X,Y,Z] [--correct]\n\n" +
            "Writes a copy of every session (files, or folders searched for *.egosession) into DIR with each controller\n" +
            "sample p, R replaced by p + R*offset, R*turn: the grip a runtime would report if its grip frame sat that far\n" +
            "from the model's controller frame (the wrist's axes, signals.md). Offsets are in the left controller's\n" +
            "frame; the right one is mirrored in x. The head and the ground truth are copied unchanged.\n\n" +
            "  --offset X,Y,Z  displacement in cm (default 0,0,0; -X runs along the left hand towards the fingers)\n" +
            "  --turn DEG      rotation in degrees about --axis (default 0)\n" +
            "  --axis X,Y,Z    rotation axis in the left controller's frame (default 0,1,0: the palm's normal)\n" +
            "  --correct       then apply GripToWrist.Undoing(offset, turn), as a runtime configured for that grip does\n";

        public static int Run(string[] args)
        {
            CommandLine cl = CommandLine.Parse("grip", args, 1, new[] { "out", "offset", "turn", "axis" }, new[] { "correct" });
            if (cl.Help) { Console.Out.Write(Usage); return ExitCode.Ok; }
            if (cl.Positionals.Count == 0) throw CliError.Usage("grip: give at least one session file or folder.\n" + Usage);
            string outDir = cl.String("out");
            if (string.IsNullOrEmpty(outDir)) throw CliError.Usage("grip: --out DIR is required.\n" + Usage);
            Vec3 offset = ParseVector(cl.String("offset", "0,0,0"), "offset") * 0.01f;
            float turnDeg = cl.Float("grip", "turn", 0f, -180f, 180f);
            Vec3 axis = ParseVector(cl.String("axis", "0,1,0"), "axis");
            if (!(axis.Length > 1e-6f)) throw CliError.Usage("grip: --axis must not be zero.");
            Quat turn = Rotation.FromAxisAngle(axis / axis.Length, turnDeg * MathF.PI / 180f);
            bool correct = cl.Flag("correct");

            List<string> files = SessionFiles.Expand(cl.Positionals);
            Directory.CreateDirectory(outDir);
            var names = new HashSet<string>(StringComparer.Ordinal);
            GripToWrist undo = GripToWrist.Undoing(offset, turn);
            foreach (string file in files)
            {
                string name = SessionFiles.NameOf(file);
                if (!names.Add(name)) throw CliError.Input($"grip: two sessions named '{name}'; their copies would overwrite each other in {outDir}.");
                string target = Path.Combine(outDir, name + SessionFiles.Extension);
                if (Path.GetFullPath(target) == Path.GetFullPath(file))
                    throw CliError.Usage($"grip: {file} would be overwritten; pick another --out.");
                Session session = SessionFiles.Read(file).Session;
                Displace(session, offset, turn, correct ? undo : GripToWrist.Identity);
                SessionWriter.WriteFile(target, session);
                Console.Error.WriteLine($"wrote {target}");
            }
            Console.Out.WriteLine(string.Format(CultureInfo.InvariantCulture,
                "{0} session(s) -> {1}: grip offset ({2:0.###}, {3:0.###}, {4:0.###}) cm, turn {5:0.###} deg about ({6:0.###}, {7:0.###}, {8:0.###}){9}",
                files.Count, outDir, offset.x * 100f, offset.y * 100f, offset.z * 100f, turnDeg, axis.x, axis.y, axis.z,
                correct ? ", corrected with GripToWrist.Undoing" : ""));
            return ExitCode.Ok;
        }

        /// <summary>Displaces every controller sample in place: <c>p + R o, R q</c> (left; mirrored for the right), then <paramref name="correction"/>.</summary>
        public static void Displace(Session session, Vec3 offset, Quat turn, in GripToWrist correction)
        {
            GripToWrist displacement = GripToWrist.Mirrored(offset, turn);
            for (int i = 0; i < session.samples.Length; i++)
            {
                int d = session.samples[i].device;
                if (d != (int)Device.LeftController && d != (int)Device.RightController) continue;
                DevicePose reported = displacement.Apply((Device)d, session.samples[i].pose);
                session.samples[i].pose = correction.Apply((Device)d, reported);
            }
        }

        static Vec3 ParseVector(string text, string name)
        {
            string[] parts = text.Split(',');
            var v = new float[3];
            if (parts.Length != 3) throw CliError.Usage($"grip: --{name} takes X,Y,Z, got '{text}'.");
            for (int i = 0; i < 3; i++)
                if (!float.TryParse(parts[i], NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) || !float.IsFinite(v[i]))
                    throw CliError.Usage($"grip: --{name} takes three numbers X,Y,Z, got '{text}'.");
            return new Vec3(v[0], v[1], v[2]);
        }
    }
}
