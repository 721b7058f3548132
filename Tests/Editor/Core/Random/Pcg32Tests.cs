using System;
using System.Numerics;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class Pcg32Tests
    {
        static readonly BigInteger Mod64 = BigInteger.One << 64;
        static readonly BigInteger Mod32 = BigInteger.One << 32;

        /// <summary>signals.md's generator written with arbitrary-precision integers and explicit reductions,
        /// so wrap-around or shift-masking slips in the ulong version cannot hide in both.</summary>
        sealed class BigPcg
        {
            BigInteger _state;
            readonly BigInteger _inc;
            static readonly BigInteger Mul = BigInteger.Parse("6364136223846793005");

            public BigPcg(BigInteger seed)
            {
                _inc = (BigInteger.Parse("0da3e39cb94b95bdb", System.Globalization.NumberStyles.HexNumber) * 2 + 1) % Mod64;
                _state = 0;
                Next();
                _state = (_state + seed) % Mod64;
                Next();
            }

            public BigInteger Next()
            {
                BigInteger old = _state;
                _state = (old * Mul + _inc) % Mod64;
                BigInteger xs = ((old / (1 << 18) ^ old) / (1 << 27)) % Mod32;
                int rot = (int)(old / (BigInteger.One << 59));
                BigInteger right = xs / BigInteger.Pow(2, rot);
                BigInteger left = (xs * BigInteger.Pow(2, (32 - rot) % 32)) % Mod32;
                return right | left;
            }
        }

        [TestCase(42UL)]
        [TestCase(0UL)]
        [TestCase(1UL)]
        [TestCase(123456789UL)]
        [TestCase(ulong.MaxValue)]
        public void FirstOutputsMatchArbitraryPrecisionReference(ulong seed)
        {
            var rng = new Pcg32(seed);
            var reference = new BigPcg(seed);
            for (int i = 0; i < 64; i++)
                Assert.That((BigInteger)rng.NextUInt(), Is.EqualTo(reference.Next()), "output " + i);
        }

        [Test]
        public void UniformAndGaussianFollowTheirFormulasOnTheRawStream()
        {
            var a = new Pcg32(42);
            var b = new Pcg32(42);
            Assert.That(a.NextDouble(), Is.EqualTo(b.NextUInt() / 4294967296.0));
            double g = a.NextGaussian();
            double u1 = b.NextUInt() / 4294967296.0, u2 = b.NextUInt() / 4294967296.0;
            Assert.That(g, Is.EqualTo(Math.Sqrt(-2 * Math.Log(1 - u1)) * Math.Cos(2 * Math.PI * u2)));
        }

        [Test]
        public void GaussianHasUnitVarianceAndZeroMean()
        {
            var rng = new Pcg32(7);
            const int n = 20000;
            double sum = 0, sum2 = 0;
            for (int i = 0; i < n; i++) { double g = rng.NextGaussian(); sum += g; sum2 += g * g; }
            double mean = sum / n, variance = sum2 / n - mean * mean;
            // 5 standard errors: 1/sqrt(n) for the mean, sqrt(2/n) for the variance.
            Assert.That(Math.Abs(mean), Is.LessThan(5 / Math.Sqrt(n)));
            Assert.That(Math.Abs(variance - 1), Is.LessThan(5 * Math.Sqrt(2.0 / n)));
        }

        [Test]
        public void CopyingForksAnIdenticalStream()
        {
            var a = new Pcg32(99);
            a.NextUInt();
            var b = a;
            Assert.That(b.NextUInt(), Is.EqualTo(a.NextUInt()));
            Assert.That(a.State, Is.EqualTo(b.State));
        }

        [Test, Category("Golden")]
        public void MatchesTrainerGoldenStream()
        {
            var golden = GoldenFile.Load("rng.txt");
            int checkedSeeds = 0;
            foreach (string key in golden.Keys)
            {
                if (key.StartsWith("seed_", StringComparison.Ordinal))
                {
                    var rng = new Pcg32(ulong.Parse(key.Substring(5)));
                    double[] expected = golden.Get(key);
                    for (int i = 0; i < expected.Length; i++)
                        Assert.That((double)rng.NextUInt(), Is.EqualTo(expected[i]), key + "[" + i + "]");
                    checkedSeeds++;
                }
                else if (key.StartsWith("gauss_", StringComparison.Ordinal))
                {
                    var rng = new Pcg32(ulong.Parse(key.Substring(6)));
                    double[] expected = golden.Get(key);
                    for (int i = 0; i < expected.Length; i++)
                        Assert.That(rng.NextGaussian(), Is.EqualTo(expected[i]).Within(1e-12), key + "[" + i + "]");
                }
            }
            Assert.That(checkedSeeds, Is.GreaterThan(0), "rng.txt holds no seed_<s> key");
        }
    }
}
