using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class TrajectoryLagTests
    {
        static Vec3[] Trajectory(int frames, int joints, double delayFrames)
        {
            var p = new Vec3[frames * joints];
            for (int t = 0; t < frames; t++)
                for (int j = 0; j < joints; j++)
                {
                    double s = (t - delayFrames) / 60.0;
                    p[t * joints + j] = new Vec3((float)(0.3 * Math.Sin(2 * Math.PI * 0.9 * s + j)), (float)(0.1 * Math.Cos(2 * Math.PI * 1.7 * s)), 0.05f * j);
                }
            return p;
        }

        [Test]
        public void FindsAWholeAndAFractionalDelay()
        {
            foreach (double delay in new[] { 0.0, 0.4, 3.0, 2.5, 6.25, -1.5 })
            {
                var lag = new TrajectoryLag();
                lag.Add(Trajectory(600, 4, delay), Trajectory(600, 4, 0.0), 600, 4);
                Assert.AreEqual(delay, lag.BestLagFrames(), 0.15, "delay " + delay);
            }
        }

        [Test]
        public void AnExponentialSmoothingOfANoisyMotionLagsByItsGroupDelayAndNothingAddedIsNaN()
        {
            // y = a x + (1 - a) y_prev delays slow motion by (1 - a) / a frames (a = 0.25: 3 frames), even when the
            // input carries millimetre noise frame to frame.
            var lag = new TrajectoryLag();
            Assert.IsNaN(lag.BestLagFrames());
            Vec3[] x = Trajectory(1200, 2, 0.0);
            var rng = new Pcg32(4);
            for (int i = 0; i < x.Length; i++) x[i] = x[i] + new Vec3(0.003f * (float)rng.NextGaussian(), 0f, 0f);
            var y = new Vec3[x.Length];
            for (int t = 0; t < 1200; t++)
                for (int j = 0; j < 2; j++)
                    y[t * 2 + j] = t == 0 ? x[j] : x[t * 2 + j] * 0.25f + y[(t - 1) * 2 + j] * 0.75f;
            lag.Add(y, x, 1200, 2);
            Assert.AreEqual(3.0, lag.BestLagFrames(), 0.2);
        }
    }
}
