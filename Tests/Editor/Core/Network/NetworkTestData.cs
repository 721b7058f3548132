using System;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>Random poses and readings for the network tests.</summary>
    static class NetworkTestData
    {
        public static Quat RandomRotation(Random rng)
        {
            double g() => Math.Sqrt(-2 * Math.Log(1 - rng.NextDouble())) * Math.Cos(2 * Math.PI * rng.NextDouble());
            return Quat.NormalizeSafe(new Quat((float)g(), (float)g(), (float)g(), (float)g()));
        }

        public static Vec3 RandomPosition(Random rng, double range) => new Vec3(
            (float)((rng.NextDouble() * 2 - 1) * range), (float)((rng.NextDouble() * 2 - 1) * range), (float)((rng.NextDouble() * 2 - 1) * range));

        public static DeviceReading Tracked(Vec3 p, Quat q) => new DeviceReading
        {
            connected = true, isTracked = true, trackingState = DeviceTrackingFlags.PositionAndRotation,
            position = p, rotation = q,
        };

        /// <summary>A player standing at <paramref name="head"/> with its hands within reach.</summary>
        public static DeviceReading[] Player(Random rng, Vec3 head)
        {
            return new[]
            {
                Tracked(head, RandomRotation(rng)),
                Tracked(head + RandomPosition(rng, 1.0), RandomRotation(rng)),
                Tracked(head + RandomPosition(rng, 1.0), RandomRotation(rng)),
            };
        }

        /// <summary>Half a float's spacing at the magnitude of <paramref name="v"/> (m): the rounding of storing a
        /// decoded coordinate in a float.</summary>
        public static double HalfUlp(float v)
        {
            float a = Math.Abs(v);
            return (BitConverter.Int32BitsToSingle(BitConverter.SingleToInt32Bits(a) + 1) - a) * 0.5;
        }
    }
}
