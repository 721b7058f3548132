using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class MotionSamplerTests
    {
        static MotionModelInfo Info(MotionModelMode mode = MotionModelMode.Diffusion)
        {
            var info = MotionModelInfo.Identity(125, mode);
            for (int i = 0; i < 125; i++) { info.SampleMean[i] = 0.5f * i; info.SampleStd[i] = 2f; }
            return info;
        }

        static float[] Cond(float first)
        {
            var c = new float[ConditionLayout.Size];
            c[0] = first;
            return c;
        }

        [Test]
        public void AnOracleDenoiserGivesItsCleanSampleDenormalisedForAnyK([Values(1, 2, 5, 10)] int k)
        {
            var den = new OracleDenoiser();
            for (int i = 0; i < 125; i++) den.Clean[i] = (float)Math.Sin(i);
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(), k, 7);
            var x = new float[125];
            sampler.Step(Cond(0f), x);
            for (int i = 0; i < 125; i++) Assert.AreEqual(den.Clean[i] * 2f + 0.5f * i, x[i], 1e-4, "element " + i);
            Assert.AreEqual(k, den.Steps.Count, "one denoiser call per DDIM step");
        }

        [Test]
        public void WithFullRefreshNoiseIsOneContinuingPcg32StreamFrameAfterFrame()
        {
            var den = new OracleDenoiser { RecordInputs = true };
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(), 5, 7) { NoiseRefresh = 1f };
            var x = new float[125];
            for (int f = 0; f < 3; f++) sampler.Step(Cond(f), x);
            var rng = new Pcg32(7);
            for (int f = 0; f < 3; f++)
                for (int i = 0; i < 125; i++)
                    Assert.AreEqual((float)rng.NextGaussian(), den.FirstInputs[f][i], "frame " + f + " element " + i);
        }

        [Test]
        public void ByDefaultTheFirstNoiseDrawIsReusedOnEveryFrameUntilARestart()
        {
            var den = new OracleDenoiser { RecordInputs = true };
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(), 5, 7);
            Assert.AreEqual(0f, sampler.NoiseRefresh);
            var x = new float[125];
            for (int f = 0; f < 3; f++) sampler.Step(Cond(f), x);
            sampler.ResetState();                      // a teleport keeps the session's noise
            sampler.Step(Cond(3), x);
            sampler.Restart(8);                        // a new session draws anew
            sampler.Step(Cond(4), x);
            var first = new Pcg32(7);
            var next = new Pcg32(8);
            for (int i = 0; i < 125; i++)
            {
                float e0 = (float)first.NextGaussian();
                for (int f = 0; f < 4; f++) Assert.AreEqual(e0, den.FirstInputs[f][i], "frame " + f + " element " + i);
                Assert.AreEqual((float)next.NextGaussian(), den.FirstInputs[4][i], "after restart, element " + i);
            }
        }

        [Test]
        public void PartialRefreshFollowsTheDocumentedRecursion()
        {
            const float r = 0.3f;
            var den = new OracleDenoiser { RecordInputs = true };
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(), 5, 7) { NoiseRefresh = r };
            var x = new float[125];
            for (int f = 0; f < 3; f++) sampler.Step(Cond(f), x);
            var rng = new Pcg32(7);
            var fresh = new double[3, 125];
            for (int f = 0; f < 3; f++) for (int i = 0; i < 125; i++) fresh[f, i] = (float)rng.NextGaussian();
            for (int i = 0; i < 125; i++)
            {
                double n = fresh[0, i];
                Assert.AreEqual(n, den.FirstInputs[0][i], 0.0);
                for (int f = 1; f < 3; f++)
                {
                    n = Math.Sqrt(1 - r) * n + Math.Sqrt(r) * fresh[f, i];
                    Assert.AreEqual(n, den.FirstInputs[f][i], 1e-5, "frame " + f + " element " + i);
                }
            }
            sampler.NoiseRefresh = float.NaN;
            Assert.AreEqual(0f, sampler.NoiseRefresh, "non-finite refresh falls back to coherent noise");
            sampler.NoiseRefresh = 4f;
            Assert.AreEqual(1f, sampler.NoiseRefresh);
        }

        [Test]
        public void StateAdvancesPerTickAndResetsToZeros()
        {
            var enc = new CountingEncoder();
            var sampler = new MotionSampler(enc, new OracleDenoiser(), Info(), 2, 1);
            var x = new float[125];
            sampler.Step(Cond(0f), x);
            sampler.Step(Cond(0f), x);
            Assert.AreEqual(2f, sampler.State[0]);
            sampler.ResetState();
            Assert.AreEqual(0f, sampler.State[3]);
            sampler.Step(Cond(0f), x);
            Assert.AreEqual(1f, sampler.State[0]);
        }

        [Test]
        public void RestartReplaysTheNoiseStream()
        {
            var den = new OracleDenoiser { RecordInputs = true };
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(), 1, 3);
            var x = new float[125];
            sampler.Step(Cond(0f), x);
            sampler.Restart();
            sampler.Step(Cond(0f), x);
            CollectionAssert.AreEqual(den.FirstInputs[0], den.FirstInputs[1]);
        }

        [Test]
        public void RegressionCallsTheDenoiserOnceWithZerosAtStepZero()
        {
            var den = new OracleDenoiser();
            var sampler = new MotionSampler(new CountingEncoder(), den, Info(MotionModelMode.Regression), 5, 1);
            sampler.Step(Cond(0f), new float[125]);
            CollectionAssert.AreEqual(new[] { 0 }, den.Steps);
        }

        [Test]
        public void NonFiniteNetworkOutputsNeverReachTheSample()
        {
            var enc = new CountingEncoder { EmitNaN = true };
            var den = new OracleDenoiser { EmitNaN = true };
            var sampler = new MotionSampler(enc, den, Info(), 3, 1);
            var x = new float[125];
            sampler.Step(Cond(1f), x);
            for (int i = 0; i < 125; i++) Assert.IsTrue(float.IsFinite(x[i]), "element " + i);
            Assert.AreEqual(0.5f * 7, x[7], "a NaN element falls back to the mean");
            Assert.AreEqual(0f, sampler.State[0], "a NaN state is reset");
        }

        [Test]
        public void StepAllocatesNothing()
        {
            var sampler = new MotionSampler(new CountingEncoder(), new OracleDenoiser { RecordSteps = false }, Info(), 5, 1);
            var x = new float[125];
            var c = Cond(0f);
            for (int i = 0; i < 200; i++) sampler.Step(c, x);
#if EGOMDM_DOTNET
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 0; i < 1000; i++) sampler.Step(c, x);
            // Any per-step allocation costs at least 24 bytes a step; the runtime's own one-off bookkeeping
            // (tiering) may show a few bytes once, so the bound is under one byte per step.
            Assert.Less(GC.GetAllocatedBytesForCurrentThread() - before, 1000);
#endif
        }

        [Test]
        public void RefusesNetworksThatDoNotFitTogether()
        {
            Assert.Throws<ArgumentException>(() => new MotionSampler(new CountingEncoder { InputSize = 60 }, new OracleDenoiser(), Info(), 5, 1));
            Assert.Throws<ArgumentException>(() => new MotionSampler(new CountingEncoder(), new OracleDenoiser { SampleSize = 120 }, Info(), 5, 1));
            Assert.Throws<ArgumentException>(() => new MotionSampler(new CountingEncoder { ContextSize = 8 }, new OracleDenoiser(), Info(), 5, 1));
            var shortInfo = MotionModelInfo.Identity(100);
            Assert.Throws<ArgumentException>(() => new MotionSampler(new CountingEncoder(), new OracleDenoiser(), shortInfo, 5, 1));
        }

        [Test]
        public void StepsAreClampedToTheSchedule()
        {
            var sampler = new MotionSampler(new CountingEncoder(), new OracleDenoiser(), Info(), 0, 1);
            Assert.AreEqual(1, sampler.SamplingSteps);
            sampler.SamplingSteps = 5000;
            Assert.AreEqual(1000, sampler.SamplingSteps);
        }
    }
}
