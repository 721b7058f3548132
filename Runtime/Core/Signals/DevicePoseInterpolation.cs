using System.Runtime.CompilerServices;

namespace EgoMDM.Core
{
    /// <summary>
    /// The resampling rule of signals.md, "The model's tick", for one pair of bracketing samples: positions
    /// linearly, rotations by shortest-arc slerp, tracked only if both samples are.
    /// </summary>
    internal static class DevicePoseInterpolation
    {
        /// <summary>
        /// Pose at <paramref name="time"/> between <paramref name="a"/> (earlier) and <paramref name="b"/> (later).
        /// The fraction is clamped to [0, 1] (no extrapolation); equal timestamps give <paramref name="b"/>.
        /// </summary>
        public static DevicePose Between(in DevicePose a, in DevicePose b, double time)
        {
            double span = b.timestamp - a.timestamp;
            double f = span > 0.0 ? (time - a.timestamp) / span : 1.0;
            if (!(f > 0.0)) f = 0.0;
            if (f > 1.0) f = 1.0;
            float t = (float)f;
            return new DevicePose(
                LerpPrecise(a.position, b.position, f),
                Quat.Slerp(a.rotation, b.rotation, t),
                a.isTracked && b.isTracked,
                time);
        }

        /// <summary>A held sample re-stamped at the tick time.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static DevicePose Hold(in DevicePose sample, double time) =>
            new DevicePose(sample.position, sample.rotation, sample.isTracked, time);

        // In double so that a position that moves exactly linearly is reproduced to float rounding.
        static Vec3 LerpPrecise(Vec3 a, Vec3 b, double f) => new Vec3(
            (float)(a.x + (b.x - (double)a.x) * f),
            (float)(a.y + (b.y - (double)a.y) * f),
            (float)(a.z + (b.z - (double)a.z) * f));
    }
}
