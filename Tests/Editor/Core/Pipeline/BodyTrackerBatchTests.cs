using System;
using System.Collections.Generic;
using System.Linq;
using System.Runtime.InteropServices;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// <see cref="BodyTrackerBatch"/> with a deterministic batched fake model whose rows are computed one by one by
    /// the same code in a batch and alone, so a batched avatar must give its lone run's poses bit for bit: joins and
    /// leaves, slot reuse from zero state, catch-up ticks, a lost head, mixed K, batches split at MaxBatch, one
    /// batched call per stage, and no allocation per update.
    /// </summary>
    public class BodyTrackerBatchTests
    {
        /// <summary>A small recurrent net in closed form: every row sees only its own inputs.</summary>
        sealed class FakeBatchedModel : IBatchedMotionModel
        {
            public int InputSize => ConditionLayout.Size;
            public int StateSize => 6;
            public int ContextSize => 5;
            public int SampleSize => SampleLayout.Size;
            public int MaxBatch { get; set; } = 1024;
            public readonly List<int> StepBatches = new List<int>(), DenoiseBatches = new List<int>();
            public bool Record = true;
            // Not an Assert in the call: NUnit's asserts allocate, and the allocation test runs through here.
            public bool OverMaxBatch;

            public void StepBatch(int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
            {
                if (batch > MaxBatch) OverMaxBatch = true;
                if (Record) StepBatches.Add(batch);
                for (int r = 0; r < batch; r++)
                {
                    ReadOnlySpan<float> x = input.Slice(r * InputSize, InputSize), h = state.Slice(r * StateSize, StateSize);
                    float sum = 0f;
                    for (int i = 0; i < x.Length; i++) sum += x[i] * (0.01f * (i % 7) - 0.03f);
                    for (int i = 0; i < StateSize; i++) nextState[r * StateSize + i] = MathF.Tanh(0.8f * h[i] + sum * (i + 1) * 0.1f);
                    for (int i = 0; i < ContextSize; i++) context[r * ContextSize + i] = nextState[r * StateSize + i] + 0.5f * h[(i + 1) % StateSize];
                }
            }

            public void DenoiseBatch(int batch, ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> context, Span<float> clean)
            {
                if (batch > MaxBatch) OverMaxBatch = true;
                if (Record) DenoiseBatches.Add(batch);
                for (int r = 0; r < batch; r++)
                    for (int i = 0; i < SampleSize; i++)
                        clean[r * SampleSize + i] = 0.3f * noisy[r * SampleSize + i] + 0.2f * context[r * ContextSize + i % ContextSize] + 1e-4f * step;
            }
        }

        static MotionModelInfo Info() => MotionModelInfo.Identity(SampleLayout.Size);

        static BodyTrackerSettings Settings(ulong seed, int steps = 3)
        {
            var s = BodyTrackerSettings.Default;
            s.noiseSeed = seed;
            s.samplingSteps = steps;
            return s;
        }

        /// <summary>Avatar a's devices at time t: a walk of its own, and no head in frames 40..45 when it is lost.</summary>
        static void Feed(BodyTracker tracker, int a, double t, bool loseHead)
        {
            float s = (float)Math.Sin(1.3 * t + 0.7 * a), c = (float)Math.Cos(1.3 * t + 0.7 * a);
            var head = new Vec3(0.4f * s + 2f * a, 1.65f + 0.03f * c, 0.6f * (float)t);
            Quat yaw = Quat.YawRotation(0.3f * s);
            tracker.AddSample(Device.Head, new DevicePose(head, yaw, !loseHead, t));
            tracker.AddSample(Device.LeftController, new DevicePose(head + yaw * new Vec3(-0.25f, -0.45f + 0.2f * s, 0.3f), yaw, true, t));
            tracker.AddSample(Device.RightController, new DevicePose(head + yaw * new Vec3(0.25f, -0.45f - 0.2f * s, 0.3f), yaw, true, t));
        }

        static bool SameBytes(BodyPose x, BodyPose y) =>
            MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref x, 1)).SequenceEqual(MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref y, 1)));

        /// <summary>One avatar's plan: frames it is in the batch, its seed and K, and how often it updates (catch-up).</summary>
        struct Plan
        {
            public int join, leave, every, steps;
            public ulong seed;
            public bool loseHead;
        }

        /// <summary>Runs the plans in one batch and each alone, comparing every frame bit for bit; returns the batch.</summary>
        static BodyTrackerBatch RunAndCompare(FakeBatchedModel model, Plan[] plans, int frames, int capacity = 2)
        {
            var batch = new BodyTrackerBatch(model, Info(), capacity);
            var alone = new BodyTracker[plans.Length];
            var slots = new int[plans.Length];
            var now = new double[16];
            var row = new BatchedModelRow(new FakeBatchedModel { Record = false });
            int compared = 0;
            for (int f = 0; f < frames; f++)
            {
                for (int a = 0; a < plans.Length; a++)
                {
                    if (f == plans[a].leave && alone[a] != null) { Assert.IsTrue(batch.Leave(slots[a])); alone[a] = null; }
                    if (f != plans[a].join) continue;
                    slots[a] = batch.Join(Settings(plans[a].seed, plans[a].steps));
                    alone[a] = new BodyTracker(row, row, Info(), Settings(plans[a].seed, plans[a].steps));
                    CollectionAssert.AreEqual(new float[model.StateSize], batch[slots[a]].Sampler.State.ToArray(), "a joining avatar starts from zero state");
                }
                Array.Fill(now, double.NaN);
                double t = f / 60.0;
                for (int a = 0; a < plans.Length; a++)
                {
                    if (alone[a] == null) continue;
                    bool lost = plans[a].loseHead && f >= 40 && f < 46;
                    Feed(batch[slots[a]], a, t, lost);
                    Feed(alone[a], a, t, lost);
                    if ((f - plans[a].join) % plans[a].every != plans[a].every - 1) continue;
                    now[slots[a]] = t;
                    alone[a].Update(t);
                }
                batch.Update(now);
                for (int a = 0; a < plans.Length; a++)
                {
                    if (alone[a] == null) continue;
                    BodyTracker b = batch[slots[a]];
                    Assert.AreEqual(alone[a].Counters.ticks, b.Counters.ticks, $"avatar {a} ticks, frame {f}");
                    Assert.IsTrue(SameBytes(alone[a].CurrentPose, b.CurrentPose), $"avatar {a}, frame {f}");
                    CollectionAssert.AreEqual(alone[a].LastSample.ToArray(), b.LastSample.ToArray(), $"avatar {a} sample, frame {f}");
                    compared++;
                }
            }
            Assert.Greater(compared, frames, "frames compared");
            Assert.IsFalse(model.OverMaxBatch, "a call had more rows than MaxBatch");
            return batch;
        }

        [Test]
        public void BatchedAvatarsAreBitIdenticalToEachAloneThroughJoinsLeavesCatchUpAndHeadLoss()
        {
            var plans = new[]
            {
                new Plan { join = 0, leave = 1000, every = 1, steps = 3, seed = 1 },
                new Plan { join = 0, leave = 50, every = 2, steps = 3, seed = 2 },
                new Plan { join = 10, leave = 1000, every = 3, steps = 3, seed = 3, loseHead = true },
                new Plan { join = 20, leave = 35, every = 1, steps = 3, seed = 4 },
                new Plan { join = 36, leave = 1000, every = 1, steps = 3, seed = 5 },
                new Plan { join = 60, leave = 1000, every = 1, steps = 3, seed = 6 },
            };
            var model = new FakeBatchedModel();
            BodyTrackerBatch batch = RunAndCompare(model, plans, 100);
            Assert.AreEqual(4, batch.Count);
            Assert.AreEqual(4, batch.Capacity, "the slots left at 35 and 50 are taken by the avatars joining at 36 and 60");
            Assert.Greater(model.StepBatches.Count, 0);
            Assert.AreEqual(4, model.StepBatches.Max(), "the four avatars of a frame in one recurrent call");
            Assert.Greater(batch.LastRounds, 1, "the avatar updating every third frame catches up in several rounds");
        }

        [Test]
        public void AvatarsWithAnotherKRunAsTheirOwnBatchInTheSameRound()
        {
            var plans = new[]
            {
                new Plan { join = 0, leave = 1000, every = 1, steps = 3, seed = 1 },
                new Plan { join = 0, leave = 1000, every = 1, steps = 5, seed = 2 },
                new Plan { join = 0, leave = 1000, every = 1, steps = 3, seed = 3 },
            };
            var model = new FakeBatchedModel();
            RunAndCompare(model, plans, 30);
            // Per frame: one recurrent call of 3 rows, then 3 DDIM calls of the two K = 3 rows and 5 of the K = 5 row.
            Assert.AreEqual(3, model.StepBatches[model.StepBatches.Count - 1]);
            int twos = 0, ones = 0;
            foreach (int b in model.DenoiseBatches) { if (b == 2) twos++; else if (b == 1) ones++; }
            Assert.AreEqual(3 * model.StepBatches.Count, twos);
            Assert.AreEqual(5 * model.StepBatches.Count, ones);
        }

        [Test]
        public void BatchesBeyondTheModelsMaxBatchAreSplit()
        {
            var plans = new Plan[7];
            for (int a = 0; a < plans.Length; a++) plans[a] = new Plan { join = 0, leave = 1000, every = 1, steps = 2, seed = (ulong)a };
            var model = new FakeBatchedModel { MaxBatch = 3 };
            RunAndCompare(model, plans, 20, capacity: 8);
            CollectionAssert.AreEqual(new[] { 3, 3, 1 }, model.StepBatches.GetRange(model.StepBatches.Count - 3, 3));
        }

        [Test]
        public void OneBatchedCallPerStageAndFrame()
        {
            var model = new FakeBatchedModel();
            var batch = new BodyTrackerBatch(model, Info(), 8);
            for (int a = 0; a < 5; a++) batch.Join(Settings((ulong)a, 4));
            for (int f = 0; f < 10; f++)
            {
                for (int a = 0; a < 5; a++) Feed(batch[a], a, f / 60.0, false);
                batch.Update(f / 60.0);
            }
            Assert.AreEqual(10, model.StepBatches.Count, "recurrent calls: one per frame");
            Assert.AreEqual(40, model.DenoiseBatches.Count, "denoiser calls: K per frame");
            Assert.IsTrue(model.StepBatches.TrueForAll(b => b == 5) && model.DenoiseBatches.TrueForAll(b => b == 5), "every call has the five avatars");
            Assert.AreEqual(5, batch.LastRows);
            Assert.AreEqual(1, batch.LastRounds);
        }

        [Test]
        public void LeavingAndFreeSlotsAreHandled()
        {
            var batch = new BodyTrackerBatch(new FakeBatchedModel(), Info(), 2);
            int a = batch.Join(Settings(1)), b = batch.Join(Settings(2));
            Assert.IsFalse(batch.Leave(5), "a slot beyond the capacity");
            Assert.IsTrue(batch.Leave(a));
            Assert.IsFalse(batch.Leave(a), "a slot already free");
            Assert.IsNull(batch[a]);
            Assert.IsFalse(batch.IsActive(a));
            Assert.IsTrue(batch.IsActive(b));
            Assert.AreEqual(0, batch.Update(1.0), "no samples yet: no ticks");
            Assert.Throws<ArgumentException>(() => new BodyTrackerBatch(new BadModel(), Info()));
        }

        sealed class BadModel : IBatchedMotionModel
        {
            public int InputSize => 12;
            public int StateSize => 4;
            public int ContextSize => 4;
            public int SampleSize => SampleLayout.Size;
            public int MaxBatch => 8;
            public void StepBatch(int batch, ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context) { }
            public void DenoiseBatch(int batch, ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> context, Span<float> clean) { }
        }

        [Test]
        public void UpdateAllocatesNothing()
        {
            var model = new FakeBatchedModel { Record = false };
            var batch = new BodyTrackerBatch(model, Info(), 8);
            for (int a = 0; a < 6; a++) batch.Join(Settings((ulong)a));
            batch[2].DeferDecode = true;
            int frame = 0;
            var decoded = new BodyPose[2];
            AllocationMeter.AssertNoAllocation(50, _ =>
            {
                double t = frame++ / 60.0;
                for (int a = 0; a < 6; a++) Feed(batch[a], a, t, false);
                batch.Update(t);
                BodyTracker d = batch[2];
                int n = d.PendingDecodeCount;
                for (int i = 0; i < n; i++) DecodeRequest.Decode(d.PendingDecode(i), ref decoded[i]);
                d.CompleteDecode(decoded.AsSpan(0, n));
            }, "BodyTrackerBatch.Update of six avatars");
        }
    }
}
