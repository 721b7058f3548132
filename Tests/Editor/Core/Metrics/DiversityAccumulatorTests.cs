using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DiversityAccumulatorTests
    {
        static readonly int[] Lower = { 1, 2, 4, 5, 7, 8, 10, 11 };

        [Test]
        public void MeanPairwiseLowerBodyDistanceOfThreeSamples()
        {
            // Sample b = a + (3, 0, 4) cm on the lower body, c = a + (0, 10, 0) cm; upper-body differences are
            // ignored. Pairs: ab 5, ac 10, bc |(3, -10, 4)| = sqrt(125) -> (15 + sqrt(125)) / 3.
            var s = new Vec3[3 * 22];
            for (int j = 0; j < 22; j++) { s[j] = new Vec3(0, 1, 0); s[22 + j] = new Vec3(0, 1, 0); s[44 + j] = new Vec3(5, 5, 5); }
            foreach (int j in Lower)
            {
                s[22 + j] = new Vec3(0.03f, 1, 0.04f);
                s[44 + j] = new Vec3(0, 1.1f, 0);
            }
            var acc = new DiversityAccumulator();
            acc.AddFrame(s, 3);
            acc.AddFrame(s, 3);
            acc.EndInput();
            double expected = (15 + System.Math.Sqrt(125)) / 3;
            Assert.That(acc.Result, Is.EqualTo(expected).Within(1e-4));

            // A second input whose samples coincide: the report is the mean over inputs.
            var same = new Vec3[2 * 22];
            acc.AddFrame(same, 2);
            acc.EndInput();
            Assert.That(acc.Inputs, Is.EqualTo(2));
            Assert.That(acc.Result, Is.EqualTo(expected / 2).Within(1e-4));
        }

        [Test]
        public void FewerThanTwoSamplesContributeNothing()
        {
            var acc = new DiversityAccumulator();
            acc.AddFrame(new Vec3[22], 1);
            acc.EndInput();
            Assert.That(acc.Inputs, Is.EqualTo(0));
            Assert.That(acc.Result, Is.EqualTo(0.0));
        }
    }
}
