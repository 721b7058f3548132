using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DiffusionScheduleTests
    {
        [Test]
        public void AlphaBarEqualsTheCosineRatioWhileBetaIsUnclipped()
        {
            // The product telescopes: alphaBar_t = f(t+1) / f(0) as long as no beta hits 0.999.
            var s = DiffusionSchedule.Cosine();
            Assert.That(s.Steps, Is.EqualTo(1000));
            double F(int t) { double c = Math.Cos((t / 1000.0 + 0.008) / 1.008 * Math.PI / 2); return c * c; }
            foreach (int t in new[] { 0, 1, 10, 199, 500, 900, 998 })
                Assert.That(s.AlphaBar(t), Is.EqualTo(F(t + 1) / F(0)).Within(1e-12 + 1e-10 * s.AlphaBar(t)), "t=" + t);
            // f(1000) = 0 gives beta = 1, clipped to 0.999.
            Assert.That(s.AlphaBar(999), Is.EqualTo(s.AlphaBar(998) * 0.001).Within(1e-18));
            Assert.That(s.SqrtAlphaBar(500), Is.EqualTo(Math.Sqrt(s.AlphaBar(500))));
            Assert.That(s.SqrtOneMinusAlphaBar(500), Is.EqualTo(Math.Sqrt(1 - s.AlphaBar(500))));
        }

        [Test]
        public void AlphaBarDecreasesStrictlyFromNearOne()
        {
            var s = DiffusionSchedule.Cosine();
            Assert.That(s.AlphaBar(0), Is.LessThan(1.0).And.GreaterThan(0.9999));
            for (int t = 1; t < 1000; t++) Assert.That(s.AlphaBar(t), Is.LessThan(s.AlphaBar(t - 1)));
            Assert.That(s.AlphaBar(999), Is.GreaterThan(0.0));
        }

        [Test]
        public void TimestepsMatchTheDocumentedExamples()
        {
            Span<int> taus = stackalloc int[1000];
            Assert.That(DdimTimesteps.Fill(5, 1000, taus), Is.EqualTo(5));
            Assert.That(taus.Slice(0, 5).ToArray(), Is.EqualTo(new[] { 199, 399, 599, 799, 999 }));
            Assert.That(DdimTimesteps.Fill(1, 1000, taus), Is.EqualTo(1));
            Assert.That(taus[0], Is.EqualTo(999));
            Assert.That(DdimTimesteps.Fill(3, 1000, taus), Is.EqualTo(3));
            Assert.That(taus.Slice(0, 3).ToArray(), Is.EqualTo(new[] { 332, 665, 999 })); // floor(1000/3)-1, floor(2000/3)-1
            Assert.That(DdimTimesteps.Fill(1000, 1000, taus), Is.EqualTo(1000));
            for (int i = 0; i < 1000; i++) Assert.That(taus[i], Is.EqualTo(i));
            Assert.That(DdimTimesteps.Fill(0, 1000, taus), Is.EqualTo(1), "K < 1 falls back to one step");
            Assert.That(DdimTimesteps.Fill(5000, 1000, taus), Is.EqualTo(1000), "K > T is clamped to T");
        }

        [Test, Category("Golden")]
        public void MatchesTrainerGoldenSchedule()
        {
            var golden = GoldenFile.Load("schedule.txt");
            var s = DiffusionSchedule.Cosine();
            double[] alphaBar = golden.Get("alphabar");
            Assert.That(alphaBar.Length, Is.EqualTo(1000));
            for (int t = 0; t < 1000; t++)
                Assert.That(s.AlphaBar(t), Is.EqualTo(alphaBar[t]).Within(1e-12 + 1e-9 * alphaBar[t]), "t=" + t);
            int checkedKeys = 0;
            Span<int> taus = stackalloc int[1000];
            foreach (string key in golden.Keys)
            {
                if (!key.StartsWith("taus_", StringComparison.Ordinal)) continue;
                int k = int.Parse(key.Substring(5));
                double[] expected = golden.Get(key);
                int n = DdimTimesteps.Fill(k, 1000, taus);
                Assert.That(n, Is.EqualTo(expected.Length), key);
                for (int i = 0; i < n; i++) Assert.That((double)taus[i], Is.EqualTo(expected[i]), key + "[" + i + "]");
                checkedKeys++;
            }
            Assert.That(checkedKeys, Is.GreaterThan(0), "schedule.txt holds no taus_<K> key");
        }
    }
}
