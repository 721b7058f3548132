using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// How many frames one joint trajectory trails another: the shift L (-<see cref="MaxLag"/>..<see cref="MaxLag"/>
    /// frames, negative when it leads, refined
    /// between frames by a parabola through the best three) that minimises the mean squared difference of the
    /// joints' positions, <c>a(t) - b(t - L)</c>, summed over everything added. Positions rather than velocities:
    /// a low-pass's response to frame-to-frame noise peaks at no delay, so in velocities, where the noise dominates,
    /// the estimate collapses to 0; in positions the motion dominates and the estimate is the filter's delay at the
    /// speeds the motion has. Used to measure the latency the output filter adds (the filtered reconstruction
    /// against the unfiltered one of the same session, so there is no constant offset between them).
    /// </summary>
    public sealed class TrajectoryLag
    {
        public const int MaxLag = 15;

        const int Shifts = 2 * MaxLag + 1; // index = lag + MaxLag
        readonly double[] _sum = new double[Shifts];
        readonly long[] _count = new long[Shifts];

        /// <summary>Adds one session: <paramref name="lagging"/> and <paramref name="reference"/> hold
        /// <paramref name="frames"/> frames of <paramref name="joints"/> positions each, frame-major. Frames with a
        /// non-finite position in either are left out of the terms that use them.</summary>
        public void Add(ReadOnlySpan<Vec3> lagging, ReadOnlySpan<Vec3> reference, int frames, int joints)
        {
            if (frames < 1 || joints <= 0 || lagging.Length < frames * joints || reference.Length < frames * joints) return;
            for (int lag = -MaxLag; lag <= MaxLag; lag++)
            {
                for (int t = Math.Max(lag, 0); t < frames && t - lag < frames; t++)
                {
                    double s = 0;
                    bool ok = true;
                    for (int j = 0; j < joints && ok; j++)
                    {
                        Vec3 d = lagging[t * joints + j] - reference[(t - lag) * joints + j];
                        ok = d.IsFinite;
                        s += (double)d.x * d.x + (double)d.y * d.y + (double)d.z * d.z;
                    }
                    if (!ok) continue;
                    _sum[lag + MaxLag] += s;
                    _count[lag + MaxLag] += joints;
                }
            }
        }

        /// <summary>The mean squared position difference at a whole-frame shift (NaN before anything was added).</summary>
        public double Cost(int lag) =>
            lag < -MaxLag || lag > MaxLag || _count[lag + MaxLag] == 0 ? double.NaN : _sum[lag + MaxLag] / _count[lag + MaxLag];

        /// <summary>The best shift in frames (sub-frame); NaN before anything was added.</summary>
        public double BestLagFrames()
        {
            int best = int.MinValue;
            for (int l = -MaxLag; l <= MaxLag; l++)
                if (_count[l + MaxLag] > 0 && (best == int.MinValue || Cost(l) < Cost(best))) best = l;
            if (best == int.MinValue) return double.NaN;
            if (best == -MaxLag || best == MaxLag || _count[best - 1 + MaxLag] == 0 || _count[best + 1 + MaxLag] == 0) return best;
            double a = Cost(best - 1), b = Cost(best), c = Cost(best + 1);
            double den = a - 2 * b + c;
            return den > 0 ? best + 0.5 * (a - c) / den : best;
        }

        public void Clear()
        {
            Array.Clear(_sum, 0, _sum.Length);
            Array.Clear(_count, 0, _count.Length);
        }
    }
}
