using System;
using System.Diagnostics;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// A load-tolerant second opinion for a shared, oversubscribed machine (<c>-- --quick</c>): many short batches
    /// (~100 calls each, tens of microseconds, shorter than a scheduler slice), reporting the fastest batch (the cost
    /// when the process is not descheduled), the median batch, and managed bytes allocated per call on this thread.
    /// BenchmarkDotNet's long iterations absorb every preemption into the median instead.
    /// </summary>
    public static class QuickMeasure
    {
        public static void Run()
        {
            var ik = new LimbIkBenchmark();
            ik.Setup();
            Report("LimbIK.Solve x4 (one frame)", () => ik.FourLimbs());
            var signals = new SignalBuilderBenchmark();
            signals.Setup();
            Report("SignalBuilder.Build (one frame)", () => signals.OneFrame());
            var decode = new PoseDecoderBenchmark();
            decode.Setup();
            Report("PoseDecoder.Decode (one frame, IK incl.)", () => decode.OneFrame());
        }

        static void Report(string name, Func<float> op)
        {
            const int BatchSize = 100, Batches = 2000;
            float sink = 0f;
            // Tiered JIT starts counting calls only after ~100 ms and recompiles in the background: warm up by time,
            // or the measurement sees tier-0 code (ten times slower for small struct maths).
            var warm = Stopwatch.StartNew();
            while (warm.ElapsedMilliseconds < 1500)
                for (int i = 0; i < 1000; i++) sink += op();
            var perCall = new double[Batches];
            long allocatedBefore = GC.GetAllocatedBytesForCurrentThread();
            for (int b = 0; b < Batches; b++)
            {
                long t0 = Stopwatch.GetTimestamp();
                for (int i = 0; i < BatchSize; i++) sink += op();
                perCall[b] = (Stopwatch.GetTimestamp() - t0) * 1e9 / Stopwatch.Frequency / BatchSize;
            }
            long allocated = GC.GetAllocatedBytesForCurrentThread() - allocatedBefore;
            Array.Sort(perCall);
            Console.WriteLine($"{name,-44} min {perCall[0],8:F0} ns  median {perCall[Batches / 2],8:F0} ns  " +
                              $"allocated {(double)allocated / (BatchSize * Batches):F2} B/call  (sink {sink:E1})");
        }
    }
}
