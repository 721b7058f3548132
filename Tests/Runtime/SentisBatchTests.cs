using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;
#if EGOMDM_INFERENCE_ENGINE
using Unity.InferenceEngine;
#else
using Unity.Sentis;
#endif

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// The Sentis backend as <see cref="IBatchedMotionModel"/>: rows of one batched call (padded to a power of two)
    /// are what the same rows give one at a time, within 1e-5, for batch sizes on and off a power of two and beyond
    /// the capacity (split by <see cref="BodyTrackerBatch"/>'s calls).
    /// </summary>
    public class SentisBatchTests
    {
        const float Tolerance = 1e-5f;

        [TestCase(1), TestCase(3), TestCase(8)]
        public void BatchedRowsMatchRowsOneAtATime(int batch)
        {
            ModelDescription d = ModelDescription.Parse(TestModels.Manifest.text, "egomdm.json");
            Dictionary<string, float[]> g = TestModels.Golden("model.txt");
            Assert.IsTrue(SentisMotionModel.TryCreate(TestModels.Encoder, TestModels.Denoiser, d.layout, InferenceDevice.Cpu, 4,
                out SentisMotionModel model, out string error), error);
            using (model)
            {
                int inW = model.InputSize, stW = model.StateSize, ctxW = model.ContextSize, xW = model.SampleSize;
                var cond = new float[batch * inW];
                var state = new float[batch * stW];
                var x = new float[batch * xW];
                for (int r = 0; r < batch; r++)
                {
                    // Each row a different input: the golden one scaled.
                    for (int i = 0; i < inW; i++) cond[r * inW + i] = g["cond"][i] * (1f + 0.1f * r);
                    for (int i = 0; i < stW; i++) state[r * stW + i] = g["h"][i] * (1f - 0.05f * r);
                    for (int i = 0; i < xW; i++) x[r * xW + i] = 0.01f * ((i * 7 + r * 13) % 17) - 0.08f;
                }
                var next = new float[batch * stW];
                var ctx = new float[batch * ctxW];
                var clean = new float[batch * xW];
                for (int r = 0; r < batch; r += model.MaxBatch)
                {
                    int n = Math.Min(model.MaxBatch, batch - r);
                    model.StepBatch(n, cond.AsSpan(r * inW, n * inW), state.AsSpan(r * stW, n * stW), next.AsSpan(r * stW, n * stW), ctx.AsSpan(r * ctxW, n * ctxW));
                    model.DenoiseBatch(n, x.AsSpan(r * xW, n * xW), 599, ctx.AsSpan(r * ctxW, n * ctxW), clean.AsSpan(r * xW, n * xW));
                }
                var oneNext = new float[stW];
                var oneCtx = new float[ctxW];
                var oneClean = new float[xW];
                for (int r = 0; r < batch; r++)
                {
                    model.Step(cond.AsSpan(r * inW, inW), state.AsSpan(r * stW, stW), oneNext, oneCtx);
                    model.Denoise(x.AsSpan(r * xW, xW), 599, oneCtx, oneClean);
                    for (int i = 0; i < stW; i++) Assert.That(Math.Abs(next[r * stW + i] - oneNext[i]), Is.LessThanOrEqualTo(Tolerance), "h_out row " + r);
                    for (int i = 0; i < xW; i++) Assert.That(Math.Abs(clean[r * xW + i] - oneClean[i]), Is.LessThanOrEqualTo(Tolerance), "x0 row " + r);
                }
            }
        }
    }
}
