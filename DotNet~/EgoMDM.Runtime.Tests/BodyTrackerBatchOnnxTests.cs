using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The bundled model on ONNX Runtime with the bundled sample sessions as avatars of one
    /// <see cref="BodyTrackerBatch"/> (one batched recurrent step and K batched DDIM steps per tick), joining and
    /// leaving mid-way: every avatar's poses are those of its session run alone on a plain tracker with the same seed,
    /// within 1e-5, and a reused slot starts from zero state.
    /// </summary>
    public class BodyTrackerBatchOnnxTests
    {
        const float Tolerance = 1e-5f;

        /// <summary>An avatar of the test: a session played from global frame <c>join</c> until <c>leave</c>.</summary>
        sealed class Avatar
        {
            public Session session;
            public int join, leave;
            public ulong seed;
            public int slot = -1, slotHistory = -1;
            public int next;
            public BodyTracker alone;
            public int nextAlone;
            public int compared;
        }

        static Session[] Sessions()
        {
            string dir = BundledModel.SampleSessions;
            string[] files = Directory.GetFiles(dir, "*.egosession").OrderBy(f => f, StringComparer.Ordinal).ToArray();
            Assert.GreaterOrEqual(files.Length, 3, "bundled sample sessions");
            return files.Select(f =>
            {
                SessionReadResult r = SessionReader.ReadFile(f);
                Assert.IsTrue(r.IsClean, f + ": " + string.Join("; ", r.Damage));
                return r.Session;
            }).ToArray();
        }

        static BodyTrackerSettings SettingsFor(Session s, ulong seed)
        {
            var settings = BodyTrackerSettings.For(BodyShape.FromOffsets(s.metadata.restOffsets));
            settings.samplingSteps = 5;
            settings.noiseSeed = seed;
            return settings;
        }

        /// <summary>Feeds an avatar's samples up to its session frame <paramref name="f"/>; returns that frame's time.</summary>
        static double Feed(BodyTracker tracker, Session s, ref int next, int f)
        {
            double t = s.frameTimes[f];
            while (next < s.samples.Length && s.samples[next].pose.timestamp <= t + 1e-6)
            {
                DeviceSample d = s.samples[next++];
                tracker.AddSample((Device)d.device, d.pose);
            }
            return t + 1e-7;
        }

        static float MaxDifference(in BodyPose a, in BodyPose b)
        {
            float d = Vec3.Distance(a.rootPosition, b.rootPosition);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                d = Math.Max(d, Vec3.Distance(a.Position(j), b.Position(j)));
                Quat p = a.GlobalRotation(j), q = b.GlobalRotation(j);
                d = Math.Max(d, Math.Max(Math.Max(Math.Abs(p.x - q.x), Math.Abs(p.y - q.y)), Math.Max(Math.Abs(p.z - q.z), Math.Abs(p.w - q.w))));
            }
            return d;
        }

        static float MaxDifference(ReadOnlySpan<float> a, ReadOnlySpan<float> b)
        {
            float d = 0f;
            for (int i = 0; i < a.Length; i++) d = Math.Max(d, Math.Abs(a[i] - b[i]));
            return d;
        }

        [Test]
        public void BatchedAvatarsMatchEachAvatarAloneThroughJoinsAndLeaves()
        {
            Session[] sessions = Sessions();
            using var model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            using var aloneModel = OnnxMotionModel.Load(BundledModel.ModelFolder());
            int frames = sessions.Min(s => s.FrameCount);
            Assume.That(frames, Is.GreaterThan(240), "sessions long enough for joins and leaves");
            // Six avatars over three sessions: two from the start, joins at 30 and 60, leaves at 90 and 150, and two
            // that join after the leaves and take the freed slots.
            var plan = new (int session, int join, int leave)[]
            {
                (0, 0, frames), (1, 0, 150), (2, 30, frames), (0, 60, 90), (1, 100, frames), (2, 160, frames),
            };
            var avatars = plan.Select((p, i) => new Avatar
            {
                session = sessions[p.session], join = p.join, leave = p.leave, seed = (ulong)(11 + 7 * i),
            }).ToList();
            var batch = new BodyTrackerBatch(model, model.Info, capacity: 2);
            var now = new double[8];
            float worst = 0f;
            for (int g = 0; g < frames; g++)
            {
                foreach (Avatar a in avatars)
                {
                    if (g == a.leave && a.slot >= 0) { Assert.IsTrue(batch.Leave(a.slot)); a.slot = -1; }
                    if (g != a.join) continue;
                    var settings = SettingsFor(a.session, a.seed);
                    int slot = batch.Join(settings);
                    a.slot = a.slotHistory = slot;
                    batch[slot].SetTickOrigin(a.session.frameTimes[0]);
                    CollectionAssert.AreEqual(new float[model.StateSize], batch[slot].Sampler.State.ToArray(), "a joining avatar starts from zero state");
                    a.alone = new BodyTracker(aloneModel, aloneModel, aloneModel.Info, settings);
                    a.alone.SetTickOrigin(a.session.frameTimes[0]);
                }
                Array.Fill(now, double.NaN);
                foreach (Avatar a in avatars)
                {
                    if (a.slot < 0) continue;
                    if (now.Length <= a.slot) Array.Resize(ref now, a.slot + 1);
                    now[a.slot] = Feed(batch[a.slot], a.session, ref a.next, g - a.join);
                    a.alone.Update(Feed(a.alone, a.session, ref a.nextAlone, g - a.join));
                }
                batch.Update(now);
                foreach (Avatar a in avatars)
                {
                    if (a.slot < 0) continue;
                    BodyTracker b = batch[a.slot];
                    Assert.AreEqual(a.alone.Counters.ticks, b.Counters.ticks, "ticks, frame " + g);
                    if (!a.alone.HasPose) continue;
                    float d = MaxDifference(a.alone.CurrentPose, b.CurrentPose);
                    Assert.That(d, Is.LessThanOrEqualTo(Tolerance), $"avatar in slot {a.slot}, global frame {g}: pose differs by {d}");
                    float ds = MaxDifference(a.alone.LastSample, b.LastSample);
                    Assert.That(ds, Is.LessThanOrEqualTo(Tolerance), $"avatar in slot {a.slot}, global frame {g}: sample differs by {ds}");
                    worst = Math.Max(worst, Math.Max(d, ds));
                    a.compared++;
                }
            }
            TestContext.WriteLine($"largest difference from running alone: {worst}");
            Assert.Greater(avatars.Min(a => a.compared), 20, "every avatar compared");
            Assert.AreEqual(avatars[3].slotHistory, avatars[4].slotHistory, "the avatar joining at 100 takes the slot left at 90");
            Assert.AreEqual(avatars[1].slotHistory, avatars[5].slotHistory, "the avatar joining at 160 takes the slot left at 150");
            Assert.AreEqual(4, batch.Count, "avatars left at the end");
            Assert.LessOrEqual(batch.Capacity, 4, "freed slots are reused");
        }

        [Test]
        public void ChurnDoesNotChangeTheOtherAvatarsOutputs()
        {
            Session[] sessions = Sessions();
            using var model = OnnxMotionModel.Load(BundledModel.ModelFolder());
            int frames = Math.Min(200, sessions.Min(s => s.FrameCount));
            // Two steady avatars, run once alone as a pair and once with a third slot that churns every 25 frames.
            List<BodyPose>[] Run(bool churn)
            {
                var batch = new BodyTrackerBatch(model, model.Info);
                var steady = new[] { batch.Join(SettingsFor(sessions[0], 5)), batch.Join(SettingsFor(sessions[1], 6)) };
                foreach (int s in steady) batch[s].SetTickOrigin(sessions[s].frameTimes[0]);
                var next = new int[3];
                int churner = -1, churnStart = 0;
                var poses = new[] { new List<BodyPose>(), new List<BodyPose>() };
                var now = new double[4];
                for (int f = 0; f < frames; f++)
                {
                    if (churn && f % 25 == 0)
                    {
                        if (churner >= 0) batch.Leave(churner);
                        churner = batch.Join(SettingsFor(sessions[2], (ulong)f));
                        Assert.AreEqual(2, churner, "the churning avatar reuses its slot");
                        batch[churner].SetTickOrigin(sessions[2].frameTimes[0]);
                        next[2] = 0;
                        churnStart = f;
                    }
                    Array.Fill(now, double.NaN);
                    for (int i = 0; i < 2; i++) now[steady[i]] = Feed(batch[steady[i]], sessions[i], ref next[i], f);
                    if (churner >= 0) now[churner] = Feed(batch[churner], sessions[2], ref next[2], f - churnStart);
                    batch.Update(now);
                    for (int i = 0; i < 2; i++) poses[i].Add(batch[steady[i]].CurrentPose);
                }
                return poses;
            }
            List<BodyPose>[] quiet = Run(false), churned = Run(true);
            for (int i = 0; i < 2; i++)
                for (int f = 0; f < frames; f++)
                    Assert.That(MaxDifference(quiet[i][f], churned[i][f]), Is.LessThanOrEqualTo(Tolerance), $"steady avatar {i}, frame {f}");
        }
    }
}
