using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// PCG-XSH-RR 64/32 (signals.md, "Random numbers"). The trainer's Python copy produces the same stream
    /// bit for bit, so masks and initial diffusion noise drawn from a seed agree across C# and Python.
    /// A value type with no references: copy it to fork a stream, keep it in a struct field to continue one.
    /// </summary>
    [Serializable]
    internal struct Pcg32
    {
        const ulong Multiplier = 6364136223846793005UL;
        const ulong Increment = (0xda3e39cb94b95bdbUL << 1) | 1UL;
        const double TwoPow32 = 4294967296.0;

        ulong _state;

        public Pcg32(ulong seed)
        {
            _state = 0UL;
            NextUInt();
            _state += seed;
            NextUInt();
        }

        /// <summary>Raw generator state (for tests and for persisting a stream).</summary>
        public ulong State => _state;

        public uint NextUInt()
        {
            ulong old = _state;
            unchecked { _state = old * Multiplier + Increment; }
            uint xorShifted = (uint)(((old >> 18) ^ old) >> 27);
            int rot = (int)(old >> 59);
            return (xorShifted >> rot) | (xorShifted << ((32 - rot) & 31));
        }

        /// <summary>Uniform in [0, 1): next() / 2^32.</summary>
        public double NextDouble() => NextUInt() / TwoPow32;

        /// <summary>
        /// One standard normal value by Box-Muller's cosine branch; <c>1 - u1</c> lies in (0, 1] so the logarithm
        /// never sees zero. The sine branch is discarded on purpose: one value per call keeps the stream simple to mirror.
        /// </summary>
        public double NextGaussian()
        {
            double u1 = NextDouble();
            double u2 = NextDouble();
            return System.Math.Sqrt(-2.0 * System.Math.Log(1.0 - u1)) * System.Math.Cos(2.0 * System.Math.PI * u2);
        }
    }
}
