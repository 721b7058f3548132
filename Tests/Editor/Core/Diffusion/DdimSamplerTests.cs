using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DdimSamplerTests
    {
        /// <summary>Knows the true clean sample and records what it was asked, to check the sampler's trajectory.</summary>
        sealed class OracleDenoiser : IDenoiser
        {
            public readonly float[] Clean;
            public readonly List<int> Steps = new List<int>();
            public readonly List<float[]> Inputs = new List<float[]>();
            public bool Record = true;
            public OracleDenoiser(float[] clean) { Clean = clean; }
            public int SampleSize => Clean.Length;
            public int ConditionSize { get; set; }
            public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
            {
                if (Record) { Steps.Add(step); Inputs.Add(noisy.ToArray()); }
                Clean.AsSpan().CopyTo(clean);
            }
        }

        static float[] RandomVector(int n, ulong seed)
        {
            var rng = new Pcg32(seed);
            var v = new float[n];
            DdimSampler.FillNoise(ref rng, v);
            return v;
        }

        [TestCase(1), TestCase(2), TestCase(5), TestCase(10), TestCase(50), TestCase(100), TestCase(1000)]
        public void OracleDenoiserYieldsTheCleanSampleAlongTheDeterministicPath(int k)
        {
            var schedule = DiffusionSchedule.Cosine();
            float[] clean = RandomVector(125, 1), noise = RandomVector(125, 2);
            var oracle = new OracleDenoiser(clean);
            float[] x = (float[])noise.Clone(), result = new float[125];
            Assert.That(DdimSampler.Sample(oracle, schedule, k, ReadOnlySpan<float>.Empty, x, result), Is.True);
            for (int j = 0; j < 125; j++) Assert.That(result[j], Is.EqualTo(clean[j]).Within(1e-6));

            Assert.That(oracle.Steps.Count, Is.EqualTo(k));
            Assert.That(oracle.Steps[0], Is.EqualTo(999));
            Assert.That(oracle.Steps[k - 1], Is.EqualTo(1000 / k - 1));
            // With a perfect x0 the implied noise is the same at every step, so every later input lies on
            // sqrt(aB) x0 + sqrt(1 - aB) eps with eps fixed by the first step (closed form of eta = 0 DDIM).
            double a0 = schedule.SqrtAlphaBar(999), s0 = schedule.SqrtOneMinusAlphaBar(999);
            for (int i = 1; i < k; i++)
            {
                int tau = oracle.Steps[i];
                double a = schedule.SqrtAlphaBar(tau), s = schedule.SqrtOneMinusAlphaBar(tau);
                for (int j = 0; j < 125; j++)
                {
                    double eps = (noise[j] - a0 * clean[j]) / s0;
                    Assert.That(oracle.Inputs[i][j], Is.EqualTo(a * clean[j] + s * eps).Within(2e-5), $"step {i} element {j}");
                }
            }
        }

        [Test]
        public void OneStepWithAConstantDenoiserFollowsTheUpdateFormula()
        {
            // K = 2: taus 499, 999. A denoiser that returns c gives x_499 = sqrt(aB499) c + sqrt(1-aB499) (x - sqrt(aB999) c)/sqrt(1-aB999).
            var schedule = DiffusionSchedule.Cosine();
            var constant = new OracleDenoiser(new[] { 0.5f, -2f });
            float[] x = { 1f, 3f }, result = new float[2];
            DdimSampler.Sample(constant, schedule, 2, ReadOnlySpan<float>.Empty, x, result);
            Assert.That(constant.Steps, Is.EqualTo(new[] { 999, 499 }));
            double a9 = Math.Sqrt(schedule.AlphaBar(999)), s9 = Math.Sqrt(1 - schedule.AlphaBar(999));
            double a4 = Math.Sqrt(schedule.AlphaBar(499)), s4 = Math.Sqrt(1 - schedule.AlphaBar(499));
            Assert.That(constant.Inputs[1][0], Is.EqualTo(a4 * 0.5 + s4 * (1 - a9 * 0.5) / s9).Within(1e-6));
            Assert.That(constant.Inputs[1][1], Is.EqualTo(a4 * -2 + s4 * (3 - a9 * -2) / s9).Within(1e-6));
        }

        [Test]
        public void ShortBuffersOrMissingDenoiserGiveZerosNotExceptions()
        {
            var schedule = DiffusionSchedule.Cosine();
            var oracle = new OracleDenoiser(new float[4] { 1, 2, 3, 4 });
            float[] result = { 9, 9, 9, 9 };
            Assert.That(DdimSampler.Sample(oracle, schedule, 5, ReadOnlySpan<float>.Empty, new float[2], result), Is.False);
            Assert.That(result, Is.EqualTo(new float[4]));
            Assert.That(DdimSampler.Sample(null, schedule, 5, ReadOnlySpan<float>.Empty, new float[4], result), Is.False);
            Assert.That(DdimSampler.Sample(oracle, default, 5, ReadOnlySpan<float>.Empty, new float[4], result), Is.False);
            oracle.ConditionSize = 8;
            Assert.That(DdimSampler.Sample(oracle, schedule, 5, new float[7], new float[4], result), Is.False, "short condition");
            Assert.That(DdimSampler.Regress(oracle, new float[7], new float[4], result), Is.False, "short condition");
            Assert.That(oracle.Steps.Count, Is.EqualTo(0));
        }

        [Test]
        public void RegressionCallsOnceWithZeroInputAtStepZero()
        {
            var oracle = new OracleDenoiser(new float[] { 1, 2, 3 });
            float[] scratch = { 5, 5, 5 }, result = new float[3];
            Assert.That(DdimSampler.Regress(oracle, ReadOnlySpan<float>.Empty, scratch, result), Is.True);
            Assert.That(oracle.Steps, Is.EqualTo(new[] { 0 }));
            Assert.That(oracle.Inputs[0], Is.EqualTo(new float[3]));
            Assert.That(result, Is.EqualTo(new float[] { 1, 2, 3 }));
        }

        [Test]
        public void SamplingAllocatesNothing()
        {
            var schedule = DiffusionSchedule.Cosine();
            var oracle = new OracleDenoiser(RandomVector(125, 3)) { Record = false };
            float[] x = new float[125], result = new float[125];
            var rng = new Pcg32(4);
            DdimSampler.FillNoise(ref rng, x);
            DdimSampler.Sample(oracle, schedule, 5, ReadOnlySpan<float>.Empty, x, result); // warm up JIT
            AllocationMeter.AssertNoAllocation(100, i =>
            {
                DdimSampler.FillNoise(ref rng, x);
                DdimSampler.Sample(oracle, schedule, 5, ReadOnlySpan<float>.Empty, x, result);
            }, "DdimSampler.FillNoise + Sample");
        }
    }
}
