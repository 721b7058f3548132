using System;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Measures managed allocation of a per-frame call. The runtime's per-thread counter can move by one minimum-size
    /// object (24 bytes) when a garbage collection triggered by another thread re-seats this thread's allocation
    /// context, so the body runs in several rounds: a per-call allocation shows in every round as at least
    /// calls × 24 bytes, while that artefact shows in one round at most.
    /// </summary>
    static class AllocationMeter
    {
        public static void AssertNoAllocation(int callsPerRound, Action<int> call, string what)
        {
            for (int i = 0; i < 100; i++) call(i);
            long best = long.MaxValue, worst = 0;
            for (int round = 0; round < 4; round++)
            {
                long before = GC.GetAllocatedBytesForCurrentThread();
                for (int i = 0; i < callsPerRound; i++) call(i);
                long bytes = GC.GetAllocatedBytesForCurrentThread() - before;
                best = Math.Min(best, bytes);
                worst = Math.Max(worst, bytes);
            }
            Assert.That(best, Is.EqualTo(0), what + ": bytes allocated in the best round of " + callsPerRound + " calls");
            Assert.That(worst, Is.LessThan(callsPerRound), what + ": bytes allocated in the worst round");
        }
    }
}
