using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class FootPlanterTests
    {
        const int LeftAnkle = 79 + 3 * 6;   // SampleLayout.RelativePosition of L_ankle, written out as the reference
        const int RightAnkle = 79 + 3 * 7;

        static float[] StandingSample(float leftContact, float rightContact)
        {
            var x = new float[SampleLayout.Size];
            x[0] = leftContact;
            x[1] = rightContact;
            x[4] = 0.01f; x[5] = 0.93f; x[6] = 0.02f;
            x[LeftAnkle] = -0.1f; x[LeftAnkle + 1] = -0.85f; x[LeftAnkle + 2] = 0.03f;
            x[RightAnkle] = 0.1f; x[RightAnkle + 1] = -0.85f; x[RightAnkle + 2] = -0.02f;
            return x;
        }

        static Vec3 WorldAnkle(float[] x, int start, in CanonicalFrame frame) =>
            frame.ToWorldPoint(new Vec3(x[4] + x[start], x[5] + x[start + 1], x[6] + x[start + 2]));

        // A user walking forward and turning: the canonical frame moves 1.5 cm and turns 0.02 rad per tick.
        static CanonicalFrame Walking(int tick) =>
            new CanonicalFrame(new Vec3(0.015f * tick, 0f, 0.004f * tick), 0.3f + 0.02f * tick);

        [Test]
        public void PlanterMatchesTheTrainerOnTheGoldenSession()
        {
            GoldenFile g = GoldenFile.Load("footplant.txt");
            int n = (int)g.Scalar("frames");
            float[] weights = g.GetFloats("weights");
            float[] origin = g.GetFloats("origin"), yaw = g.GetFloats("yaw"), x0 = g.GetFloats("x0");
            float[] nanEntries = g.GetFloats("nan_entries");
            Assert.That(x0.Length, Is.EqualTo(n * SampleLayout.Size));
            Assert.That(weights.Length, Is.GreaterThanOrEqualTo(2));
            for (int wi = 0; wi < weights.Length; wi++)
            {
                float[] expected = g.GetFloats("planted_" + wi);
                var planter = new FootPlanter();
                int pulledFrames = 0;
                for (int t = 0; t < n; t++)
                {
                    var x = new float[SampleLayout.Size];
                    Array.Copy(x0, t * SampleLayout.Size, x, 0, SampleLayout.Size);
                    for (int e = 0; e < nanEntries.Length; e += 2)
                        if ((int)nanEntries[e] == t) x[(int)nanEntries[e + 1]] = float.NaN;
                    float before = x[LeftAnkle] + x[RightAnkle];
                    planter.Apply(x, new CanonicalFrame(new Vec3(origin[3 * t], origin[3 * t + 1], origin[3 * t + 2]), yaw[t]),
                        weights[wi]);
                    if (x[LeftAnkle] + x[RightAnkle] != before) pulledFrames++;
                    for (int k = 0; k < 6; k++)
                    {
                        float got = x[(k < 3 ? LeftAnkle : RightAnkle) + k % 3];
                        if (float.IsNaN(got)) continue; // a NaN input entry stays NaN; the file holds 0 there
                        Assert.That(got, Is.EqualTo(expected[6 * t + k]).Within(1e-5f),
                            $"weight {weights[wi]} frame {t} ankle entry {k}");
                    }
                }
                // The golden session must exercise the pull whenever the weight does (a file of no-ops proves nothing).
                if (weights[wi] > 0f) Assert.That(pulledFrames, Is.GreaterThan(n / 2), "weight " + weights[wi]);
                else Assert.That(pulledFrames, Is.Zero);
            }
        }

        [Test]
        public void AFootInFullContactWithWeightOneStaysWhereItStoodWhileTheUserWalksAndTurns()
        {
            var planter = new FootPlanter();
            Vec3 first = default;
            for (int t = 0; t < 10; t++)
            {
                float[] x = StandingSample(1f, 0f);
                CanonicalFrame frame = Walking(t);
                planter.Apply(x, frame, 1f);
                Vec3 w = WorldAnkle(x, LeftAnkle, frame);
                if (t == 0) first = w;
                Assert.That(w.x, Is.EqualTo(first.x).Within(1e-5f), "tick " + t);
                Assert.That(w.z, Is.EqualTo(first.z).Within(1e-5f), "tick " + t);
                // Height is the network's: the plant is horizontal only.
                Assert.That(x[LeftAnkle + 1], Is.EqualTo(-0.85f));
            }
            Assert.That(planter.HasPlant(0), Is.True);
        }

        [Test]
        public void PartialWeightMovesTheAnkleThatShareOfTheWayBack()
        {
            var planter = new FootPlanter();
            float[] x = StandingSample(0.8f, 0f);
            planter.Apply(x, Walking(0), 0.5f);
            Vec3 planted = WorldAnkle(x, LeftAnkle, Walking(0));
            float[] next = StandingSample(0.8f, 0f);
            Vec3 free = WorldAnkle(next, LeftAnkle, Walking(1));
            planter.Apply(next, Walking(1), 0.5f);
            Vec3 got = WorldAnkle(next, LeftAnkle, Walking(1));
            // Closed form: free + 0.5 * 0.8 * (planted - free), horizontally.
            Assert.That(got.x, Is.EqualTo(free.x + 0.4f * (planted.x - free.x)).Within(1e-5f));
            Assert.That(got.z, Is.EqualTo(free.z + 0.4f * (planted.z - free.z)).Within(1e-5f));
        }

        [Test]
        public void OnlyTheAnklesOfContactFeetChange()
        {
            var planter = new FootPlanter();
            planter.Apply(StandingSample(0f, 1f), Walking(0), 1f);
            float[] x = StandingSample(0f, 1f);
            float[] original = (float[])x.Clone();
            planter.Apply(x, Walking(1), 1f);
            for (int i = 0; i < SampleLayout.Size; i++)
            {
                bool rightAnkleHorizontal = i == RightAnkle || i == RightAnkle + 2;
                if (rightAnkleHorizontal) Assert.That(x[i], Is.Not.EqualTo(original[i]), "entry " + i);
                else Assert.That(x[i], Is.EqualTo(original[i]), "entry " + i);
            }
        }

        [Test]
        public void WeightZeroChangesNothingButRemembersTheFeet()
        {
            var planter = new FootPlanter();
            for (int t = 0; t < 3; t++)
            {
                float[] x = StandingSample(1f, 1f);
                float[] original = (float[])x.Clone();
                planter.Apply(x, Walking(t), 0f);
                Assert.That(x, Is.EqualTo(original));
            }
            Assert.That(planter.HasPlant(0) && planter.HasPlant(1), Is.True);
            Vec3 expected = WorldAnkle(StandingSample(1f, 1f), RightAnkle, Walking(2));
            Assert.That(Vec3.Distance(planter.Planted(1), expected), Is.LessThan(1e-5f));
        }

        [Test]
        public void AnAnkleFurtherThanTheReleaseDistanceLetsGo()
        {
            var planter = new FootPlanter();
            planter.Apply(StandingSample(1f, 1f), CanonicalFrame.Identity, 1f);
            // The frame jumps 0.3 m sideways, beyond the 0.2 m release.
            float[] x = StandingSample(1f, 1f);
            float[] original = (float[])x.Clone();
            planter.Apply(x, new CanonicalFrame(new Vec3(FootPlanter.ReleaseDistance + 0.1f, 0f, 0f), 0f), 1f);
            Assert.That(x, Is.EqualTo(original), "released: the network's ankle");
            // Just inside the release distance it is still pulled all the way.
            planter = new FootPlanter();
            planter.Apply(StandingSample(1f, 1f), CanonicalFrame.Identity, 1f);
            x = StandingSample(1f, 1f);
            planter.Apply(x, new CanonicalFrame(new Vec3(FootPlanter.ReleaseDistance - 0.01f, 0f, 0f), 0f), 1f);
            Assert.That(x[LeftAnkle], Is.EqualTo(-0.1f - (FootPlanter.ReleaseDistance - 0.01f)).Within(1e-5f));
        }

        [Test]
        public void NonFiniteInputsLeaveTheAnkleAloneAndForgetIt()
        {
            var planter = new FootPlanter();
            planter.Apply(StandingSample(1f, 1f), CanonicalFrame.Identity, 1f);
            float[] x = StandingSample(1f, 1f);
            x[LeftAnkle + 2] = float.NaN;
            x[1] = float.NaN; // the right contact: no pull, the ankle is still remembered
            float[] original = (float[])x.Clone();
            var moved = new CanonicalFrame(new Vec3(0.05f, 0f, 0f), 0f);
            Assert.DoesNotThrow(() => planter.Apply(x, moved, 1f));
            Assert.That(x[LeftAnkle], Is.EqualTo(original[LeftAnkle]));
            Assert.That(x[RightAnkle], Is.EqualTo(original[RightAnkle]));
            Assert.That(planter.HasPlant(0), Is.False);
            Assert.That(planter.HasPlant(1), Is.True);
            // The next tick has nothing to pull the left ankle toward.
            float[] y = StandingSample(1f, 1f);
            planter.Apply(y, new CanonicalFrame(new Vec3(0.1f, 0f, 0f), 0f), 1f);
            Assert.That(y[LeftAnkle], Is.EqualTo(-0.1f));
            Assert.That(y[RightAnkle], Is.Not.EqualTo(0.1f));
            // A NaN pelvis forgets both; a corrupt frame or weight does not throw.
            float[] z = StandingSample(1f, 1f);
            z[5] = float.PositiveInfinity;
            planter.Apply(z, moved, 1f);
            Assert.That(planter.HasPlant(0) || planter.HasPlant(1), Is.False);
            var corrupt = new CanonicalFrame { origin = new Vec3(float.NaN, 0f, 0f), yaw = float.NaN, rotation = default };
            Assert.DoesNotThrow(() => planter.Apply(StandingSample(1f, 1f), corrupt, float.NaN));
        }

        [Test]
        public void AShortSampleIsLeftAloneAndResetsThePlanter()
        {
            var planter = new FootPlanter();
            planter.Apply(StandingSample(1f, 1f), CanonicalFrame.Identity, 1f);
            var shortSample = new float[10];
            Assert.DoesNotThrow(() => planter.Apply(shortSample, CanonicalFrame.Identity, 1f));
            Assert.That(shortSample, Is.All.EqualTo(0f));
            Assert.That(planter.HasPlant(0) || planter.HasPlant(1), Is.False);
        }

        [Test]
        public void ApplyAllocatesNothing()
        {
            var planter = new FootPlanter();
            float[] x = StandingSample(1f, 1f);
            AllocationMeter.AssertNoAllocation(1000, i => planter.Apply(x, Walking(i % 50), 0.5f), "FootPlanter.Apply");
        }

        [Test]
        public void IkSettingsDefaultPlantsHalfAndSanitisesTheWeight()
        {
            Assert.That(IkSettings.Default.SanitizedFootPlantWeight, Is.EqualTo(0.5f));
            Assert.That(default(IkSettings).SanitizedFootPlantWeight, Is.EqualTo(IkSettings.DefaultFootPlantWeight));
            IkSettings s = IkSettings.Default;
            s.footPlantWeight = 0f;
            Assert.That(s.SanitizedFootPlantWeight, Is.EqualTo(0f), "0 turns it off");
            s.footPlantWeight = float.NaN;
            Assert.That(s.SanitizedFootPlantWeight, Is.EqualTo(IkSettings.DefaultFootPlantWeight));
            s.footPlantWeight = 4f;
            Assert.That(s.SanitizedFootPlantWeight, Is.EqualTo(1f));
            s.footPlantWeight = -2f;
            Assert.That(s.SanitizedFootPlantWeight, Is.EqualTo(0f));
        }
    }
}
