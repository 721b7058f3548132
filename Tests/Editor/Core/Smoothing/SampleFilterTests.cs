using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The output filter on the sample: world axes, contacts untouched, off is a no-op, the trainer's mirror
    /// agrees, the settings are sanitised, and the tracker resets it with the foot plant.</summary>
    public class SampleFilterTests
    {
        const float Dt = SampleFilter.TickSeconds;
        static readonly OutputFilterSettings On = new OutputFilterSettings(true, 1f, 0.5f, 1f);

        static CanonicalFrame Turning(int tick) => new CanonicalFrame(new Vec3(0.02f * tick, 0f, -0.01f * tick), 0.2f + 0.05f * tick);

        /// <summary>A body that stands still in the world, expressed in the tick's (moving, turning) canonical frame.</summary>
        static float[] StillBodySeenFrom(in CanonicalFrame frame, float[] world)
        {
            var x = (float[])world.Clone();
            Vec3 pelvisWorld = new Vec3(world[4], world[5], world[6]);
            Vec3 pelvis = frame.ToCanonicalPoint(pelvisWorld);
            x[4] = pelvis.x; x[5] = pelvis.y; x[6] = pelvis.z;
            Set(x, 7, frame.ToCanonicalVector(Get(world, 7)));
            Set(x, 10, frame.ToCanonicalVector(Get(world, 10)));
            for (int k = 0; k < SampleLayout.RelativePositionCount; k++)
            {
                int s = SampleLayout.RelativePosition(k);
                Set(x, s, frame.ToCanonicalPoint(Get(world, s)) - pelvis);
            }
            return x;
        }

        static float[] WorldBody()
        {
            var rng = new Pcg32(9);
            var w = new float[SampleLayout.Size];
            for (int i = 0; i < w.Length; i++) w[i] = 0.3f * (float)rng.NextGaussian();
            w[4] = 0.5f; w[5] = 0.9f; w[6] = -0.2f;
            for (int k = 0; k < SampleLayout.RelativePositionCount; k++)
            {
                int s = SampleLayout.RelativePosition(k);
                w[s] += 0.5f; w[s + 1] += 0.5f; // absolute world positions near the pelvis
            }
            return w;
        }

        [Test]
        public void ABodyStillInTheWorldStaysStillWhileTheHeadWalksAndTurns()
        {
            float[] world = WorldBody();
            var state = new OneEuroState[SampleLayout.Size];
            for (int t = 0; t < 60; t++)
            {
                CanonicalFrame frame = Turning(t);
                float[] x = StillBodySeenFrom(frame, world);
                float[] before = (float[])x.Clone();
                SampleFilter.Apply(x, frame, state, On, Dt);
                for (int i = 0; i < x.Length; i++)
                    Assert.AreEqual(before[i], x[i], 2e-5, $"tick {t} entry {i}: a still body is not moved by the filter");
            }
        }

        [Test]
        public void ItSmoothsTremorButNeverTheContacts()
        {
            var rng = new Pcg32(3);
            var state = new OneEuroState[SampleLayout.Size];
            double rawJerk = 0, filteredJerk = 0;
            float prevRaw = 0, prevFiltered = 0;
            for (int t = 0; t < 120; t++)
            {
                var x = new float[SampleLayout.Size];
                for (int i = 0; i < x.Length; i++) x[i] = 0.5f + 0.01f * (float)rng.NextGaussian();
                float[] raw = (float[])x.Clone();
                SampleFilter.Apply(x, new CanonicalFrame(Vec3.Zero, 0f), state, On, Dt);
                for (int i = 0; i < SampleLayout.ContactCount; i++) Assert.AreEqual(raw[i], x[i], "contact " + i);
                if (t > 0)
                {
                    rawJerk += Math.Abs(raw[60] - prevRaw);
                    filteredJerk += Math.Abs(x[60] - prevFiltered);
                }
                prevRaw = raw[60];
                prevFiltered = x[60];
            }
            Assert.Less(filteredJerk, 0.3 * rawJerk, "frame-to-frame tremor of a local rotation entry");
        }

        [Test]
        public void OffLeavesTheSampleAloneAndForgetsTheState()
        {
            var state = new OneEuroState[SampleLayout.Size];
            var x = new float[SampleLayout.Size];
            for (int i = 0; i < x.Length; i++) x[i] = 0.01f * i;
            SampleFilter.Apply(x, new CanonicalFrame(Vec3.Zero, 0f), state, On, Dt);
            Assert.AreEqual(1, state[60].initialized);
            float[] y = (float[])x.Clone();
            for (int i = 0; i < y.Length; i++) y[i] += 1f;
            float[] expected = (float[])y.Clone();
            SampleFilter.Apply(y, new CanonicalFrame(Vec3.Zero, 0f), state, OutputFilterSettings.Default, Dt);
            Assert.AreEqual(expected, y);
            Assert.AreEqual(0, state[60].initialized);
            float[] shortSample = new float[10];
            SampleFilter.Apply(shortSample, new CanonicalFrame(Vec3.Zero, 0f), state, On, Dt);
            Assert.AreEqual(new float[10], shortSample);
        }

        [Test]
        public void SampleFilterMatchesTheTrainerOnTheGoldenSession()
        {
            GoldenFile g = GoldenFile.Load("filter.txt");
            int m = (int)g.Scalar("sample_frames");
            float[] origin = g.GetFloats("origin"), yaw = g.GetFloats("yaw"), x0 = g.GetFloats("x0");
            float[] p = g.GetFloats("sample_params"), expected = g.GetFloats("sample_filtered");
            var settings = new OutputFilterSettings(true, p[0], p[1], p[2]);
            var state = new OneEuroState[SampleLayout.Size];
            int changed = 0;
            for (int t = 0; t < m; t++)
            {
                var x = new float[SampleLayout.Size];
                Array.Copy(x0, t * SampleLayout.Size, x, 0, SampleLayout.Size);
                var frame = new CanonicalFrame(new Vec3(origin[3 * t], origin[3 * t + 1], origin[3 * t + 2]), yaw[t]);
                SampleFilter.Apply(x, frame, state, settings, Dt);
                for (int i = 0; i < SampleLayout.Size; i++)
                {
                    Assert.AreEqual(expected[t * SampleLayout.Size + i], x[i], 1e-5, $"frame {t} entry {i}");
                    if (Math.Abs(x[i] - x0[t * SampleLayout.Size + i]) > 1e-3f) changed++;
                }
            }
            Assert.Greater(changed, m * 100, "the golden session must be filtered, not passed through");
        }

        [Test]
        public void SettingsAreSanitised()
        {
            Assert.IsFalse(IkSettings.Default.SanitizedOutputFilter.enabled, "off by default");
            Assert.AreEqual(OutputFilterSettings.Default, default(IkSettings).SanitizedOutputFilter);
            Assert.AreEqual(OutputFilterSettings.Default, default(OutputFilterSettings).Sanitized());
            var bad = new OutputFilterSettings(true, float.NaN, -1f, 0f).Sanitized();
            Assert.IsTrue(bad.enabled);
            Assert.AreEqual(OutputFilterSettings.DefaultMinCutoff, bad.minCutoff);
            Assert.AreEqual(OutputFilterSettings.DefaultBeta, bad.beta);
            Assert.AreEqual(OutputFilterSettings.DefaultDerivativeCutoff, bad.derivativeCutoff);
            var big = new OutputFilterSettings(true, 1e9f, float.PositiveInfinity, 1e9f).Sanitized();
            Assert.AreEqual(OutputFilterSettings.MaxCutoff, big.minCutoff);
            Assert.AreEqual(OutputFilterSettings.DefaultBeta, big.beta);
            Assert.AreEqual(OutputFilterSettings.MaxCutoff, big.derivativeCutoff);
            var ik = IkSettings.Default;
            ik.outputFilter = new OutputFilterSettings(true, 2f, 0.1f, 1.5f);
            Assert.AreEqual(ik.outputFilter, ik.SanitizedOutputFilter);
        }

        // A walking head and a fixed pose: the filter lags the legs' world targets, so filtered and unfiltered
        // trackers differ, until a teleport or a head loss resets the filter and the next pose matches again.
        static BodyTracker Tracker(bool filter)
        {
            var denoiser = new OracleDenoiser { RecordSteps = false };
            denoiser.Clean[5] = 0.9f;
            int lk = SampleLayout.RelativePosition(4), la = SampleLayout.RelativePosition(6);
            int rk = SampleLayout.RelativePosition(5), ra = SampleLayout.RelativePosition(7);
            denoiser.Clean[lk] = -0.1f; denoiser.Clean[lk + 1] = -0.45f; denoiser.Clean[lk + 2] = 0.05f;
            denoiser.Clean[rk] = 0.1f; denoiser.Clean[rk + 1] = -0.45f; denoiser.Clean[rk + 2] = 0.05f;
            denoiser.Clean[la] = -0.1f; denoiser.Clean[la + 1] = -0.85f;
            denoiser.Clean[ra] = 0.1f; denoiser.Clean[ra + 1] = -0.85f;
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = 1;
            if (filter) settings.ik.outputFilter = new OutputFilterSettings(true, 0.5f, 0f, 1f);
            return new BodyTracker(new CountingEncoder(), denoiser, MotionModelInfo.Identity(125), settings);
        }

        static void Feed(BodyTracker t, double time, Vec3 head, bool tracked = true)
        {
            Quat facing = Quat.YawRotation(0.3f);
            t.AddSample(Device.Head, new DevicePose(head, facing, tracked, time));
            t.AddSample(Device.LeftController, new DevicePose(head + new Vec3(-0.3f, -0.4f, 0.2f), Quat.Identity, true, time));
            t.AddSample(Device.RightController, new DevicePose(head + new Vec3(0.3f, -0.4f, 0.2f), Quat.Identity, true, time));
        }

        static float AnkleGap(BodyTracker a, BodyTracker b) =>
            Vec3.Distance(a.CurrentPose.Position((int)Joint.LeftAnkle), b.CurrentPose.Position((int)Joint.LeftAnkle));

        [Test]
        public void TheTrackerResetsTheFilterOnATeleportAndAHeadLoss()
        {
            BodyTracker on = Tracker(true), off = Tracker(false);
            const double dt = 1.0 / 60.0;
            Vec3 Walk(double t) => new Vec3((float)(1.2 * t), 1.6f, (float)(0.3 * t));
            int i = 0;
            for (; i < 30; i++) { Feed(on, i * dt, Walk(i * dt)); Feed(off, i * dt, Walk(i * dt)); on.Update(i * dt); off.Update(i * dt); }
            Assert.Greater(AnkleGap(on, off), 0.005f, "the filtered legs lag the walk");
            Vec3 jump = new Vec3(4f, 0f, 3f);
            double tt = i * dt;
            Feed(on, tt, Walk(tt) + jump); Feed(off, tt, Walk(tt) + jump); on.Update(tt); off.Update(tt);
            Assert.AreEqual(1, on.Counters.teleports);
            Assert.Less(AnkleGap(on, off), 1e-5f, "the teleport restarted the filter");
            for (i++; i < 60; i++) { tt = i * dt; Feed(on, tt, Walk(tt) + jump); Feed(off, tt, Walk(tt) + jump); on.Update(tt); off.Update(tt); }
            Assert.Greater(AnkleGap(on, off), 0.005f);
            tt = i * dt;
            Feed(on, tt, Walk(tt) + jump, false); Feed(off, tt, Walk(tt) + jump, false); on.Update(tt); off.Update(tt);
            tt = ++i * dt;
            Feed(on, tt, Walk(tt) + jump); Feed(off, tt, Walk(tt) + jump); on.Update(tt); off.Update(tt);
            Assert.Less(AnkleGap(on, off), 1e-5f, "the head loss restarted the filter");
        }

        static Vec3 Get(float[] v, int s) => new Vec3(v[s], v[s + 1], v[s + 2]);
        static void Set(float[] v, int s, Vec3 p) { v[s] = p.x; v[s + 1] = p.y; v[s + 2] = p.z; }
    }
}
