using System;
using BenchmarkDotNet.Columns;
using BenchmarkDotNet.Configs;
using BenchmarkDotNet.Diagnosers;
using BenchmarkDotNet.Jobs;
using BenchmarkDotNet.Running;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// <c>dotnet run -c Release --project DotNet~/EgoMDM.Benchmarks</c> runs every benchmark with a short job
    /// (about a minute in all); BenchmarkDotNet's own arguments replace that, e.g. <c>-- --filter *LimbIk* --job medium</c>.
    /// <c>-- --quick</c> measures in-process instead, in a few seconds (see <see cref="QuickMeasure"/>).
    /// </summary>
    public static class Program
    {
        public static int Main(string[] args)
        {
            if (Array.IndexOf(args, "--quick") >= 0)
            {
                QuickMeasure.Run();
                return 0;
            }
            if (Array.IndexOf(args, "--session-resync") >= 0)
            {
                SessionResyncMeasure.Run();
                return 0;
            }
            var config = DefaultConfig.Instance
                .AddDiagnoser(MemoryDiagnoser.Default)
                .AddColumn(StatisticColumn.Min, StatisticColumn.Median, StatisticColumn.P95);
            if (Array.IndexOf(args, "--job") < 0 && Array.IndexOf(args, "-j") < 0)
                config = config.AddJob(Job.ShortRun.WithId("Short"));
            if (Array.IndexOf(args, "--filter") < 0 && Array.IndexOf(args, "-f") < 0)
                args = Append(args, "--filter", "*");
            var summaries = BenchmarkSwitcher.FromAssembly(typeof(Program).Assembly).Run(args, config);
            foreach (var s in summaries)
                if (s.HasCriticalValidationErrors) return 1;
            return 0;
        }

        static string[] Append(string[] args, params string[] more)
        {
            var all = new string[args.Length + more.Length];
            args.CopyTo(all, 0);
            more.CopyTo(all, args.Length);
            return all;
        }
    }
}
