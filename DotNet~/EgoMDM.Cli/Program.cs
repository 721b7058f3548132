using System;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Cli
{
    /// <summary>Entry point of the `egomdm` tool: dispatches the verb and maps failures to exit codes.</summary>
    public static class Program
    {
        const string Usage =
            "usage: egomdm <command> [options]     (egomdm <command> --help for its options)\n\n" +
            "Full-body VR avatars from a headset and two controllers (EgoMDM), headless.\n\n" +
            "commands:\n" +
            "  demo         reconstruct the bundled sample sessions: metrics, BVH and PNG filmstrips\n" +
            "  reconstruct  one session to a BVH file\n" +
            "  eval         metrics over sessions with ground truth\n" +
            "  bench        per-frame latency and allocation of the pipeline\n" +
            "  netsim       remote players: sessions streamed through a lossy network and rebuilt\n" +
            "  grip         copies of sessions with the controllers' grip displaced and turned (what a wrong offset costs)\n\n" +
            "exit codes: 0 ok, 1 usage, 2 input error, 3 model error\n";

        public static int Main(string[] args)
        {
            try
            {
                if (args.Length == 0) { Console.Error.Write(Usage); return ExitCode.Usage; }
                switch (args[0])
                {
                    case "-h":
                    case "--help":
                    case "help":
                        Console.Out.Write(Usage);
                        return ExitCode.Ok;
                    case "--version":
                        Console.Out.WriteLine(typeof(Program).Assembly.GetName().Version?.ToString(3) ?? "0.1.0");
                        return ExitCode.Ok;
                    case "demo": return DemoCommand.Run(args);
                    case "reconstruct": return ReconstructCommand.Run(args);
                    case "eval": return EvalCommand.Run(args);
                    case "bench": return BenchCommand.Run(args);
                    case "grip": return GripCommand.Run(args);
                    case "netsim": return NetSimCommand.Run(args);
                    default:
                        Console.Error.Write($"egomdm: unknown command '{args[0]}'.\n\n" + Usage);
                        return ExitCode.Usage;
                }
            }
            catch (CliError e)
            {
                Console.Error.WriteLine("egomdm: " + e.Message);
                return e.Code;
            }
            catch (ModelLoadException e)
            {
                Console.Error.WriteLine("egomdm: model error: " + e.Message);
                return ExitCode.Model;
            }
            catch (SessionFormatException e)
            {
                Console.Error.WriteLine("egomdm: input error: " + e.Message);
                return ExitCode.Input;
            }
            catch (System.IO.IOException e)
            {
                // A file problem no verb anticipated (disk full, a path that vanished): still the user's to fix.
                Console.Error.WriteLine("egomdm: input/output error: " + e.Message);
                return ExitCode.Input;
            }
            catch (UnauthorizedAccessException e)
            {
                Console.Error.WriteLine("egomdm: permission denied: " + e.Message);
                return ExitCode.Input;
            }
        }
    }
}
