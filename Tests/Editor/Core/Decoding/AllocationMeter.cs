using System;
using System.Linq;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Measures managed allocation of a per-frame call. The runtime's per-thread counter can move when something
    /// other than the call allocates on this thread once: a garbage collection triggered by another thread
    /// re-seating this thread's allocation context (24 bytes), or the runtime's own one-off work such as tiered
    /// compilation promoting the method (a few KB, seen once in CI). So the body runs in several rounds and a round
    /// is only counted as allocating or not: an allocation per call shows in every round, one every few thousand
    /// calls in several, while such an artefact shows in one round at most.
    /// </summary>
    static class AllocationMeter
    {
        const int Rounds = 8;

        public static void AssertNoAllocation(int callsPerRound, Action<int> call, string what)
        {
            for (int i = 0; i < 100; i++) call(i);
            var bytes = new long[Rounds];
            for (int round = 0; round < Rounds; round++)
            {
                long before = GC.GetAllocatedBytesForCurrentThread();
                for (int i = 0; i < callsPerRound; i++) call(i);
                bytes[round] = GC.GetAllocatedBytesForCurrentThread() - before;
            }
            string perRound = " (bytes per round: " + string.Join(", ", bytes) + ")";
            Assert.That(bytes.Min(), Is.EqualTo(0), what + ": bytes allocated in the best round of " + callsPerRound + " calls" + perRound);
            Assert.That(bytes.Count(b => b > 0), Is.LessThanOrEqualTo(1),
                what + ": rounds of " + callsPerRound + " calls that allocated" + perRound);
        }
    }
}
