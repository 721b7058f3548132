using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The meter that the no-allocation tests rely on must itself catch allocations.</summary>
    public class AllocationMeterTests
    {
        static object sink;

        [Test]
        public void PassesACallThatAllocatesNothing()
        {
            float acc = 0;
            AllocationMeter.AssertNoAllocation(1000, i => acc += i * 0.5f, "arithmetic");
            Assert.That(acc, Is.GreaterThan(0f));
        }

        [Test]
        public void FailsACallThatAllocatesEveryTime()
        {
            Assert.Throws<AssertionException>(() =>
                AllocationMeter.AssertNoAllocation(1000, i => sink = new float[4], "new float[4]"));
        }

        [Test]
        public void FailsACallThatAllocatesOnceEveryFewThousandCalls()
        {
            // Every 2,500th call (counted across rounds): most rounds of 1,000 calls allocate nothing, so the best
            // round is clean, but three of the eight rounds allocate.
            int calls = 0;
            Assert.Throws<AssertionException>(() =>
                AllocationMeter.AssertNoAllocation(1000, i => { if (++calls % 2500 == 0) sink = new float[4]; }, "rare"));
            Assert.That(calls, Is.EqualTo(100 + 8 * 1000));
        }
    }
}
