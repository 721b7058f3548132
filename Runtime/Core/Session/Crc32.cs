using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// CRC-32 of IEEE 802.3 (reflected polynomial 0xEDB88320, init and final XOR 0xFFFFFFFF), the checksum that
    /// guards every chunk of a recorded session (session-format.md). Table-driven: one lookup per byte.
    /// </summary>
    internal static class Crc32
    {
        const uint ReflectedPolynomial = 0xEDB88320u;

        static readonly uint[] Table = BuildTable();

        static uint[] BuildTable()
        {
            var table = new uint[256];
            for (uint n = 0; n < 256; n++)
            {
                uint c = n;
                for (int k = 0; k < 8; k++)
                    c = (c & 1u) != 0 ? ReflectedPolynomial ^ (c >> 1) : c >> 1;
                table[n] = c;
            }
            return table;
        }

        /// <summary>Checksum of <paramref name="data"/>.</summary>
        public static uint Compute(ReadOnlySpan<byte> data) => Finish(Append(Start, data));

        /// <summary>Running state before any byte; feed it through <see cref="Append"/> and close with <see cref="Finish"/>.</summary>
        public const uint Start = 0xFFFFFFFFu;

        /// <summary>Extends a running state, so that data written in pieces needs no concatenation.</summary>
        public static uint Append(uint state, ReadOnlySpan<byte> data)
        {
            uint[] table = Table;
            for (int i = 0; i < data.Length; i++)
                state = table[(state ^ data[i]) & 0xFFu] ^ (state >> 8);
            return state;
        }

        public static uint Finish(uint state) => state ^ 0xFFFFFFFFu;

        /// <summary>
        /// Checksum of A followed by B from the checksums of A and B and the length of B, without the bytes: CRC-32
        /// is linear, so <c>crc(A B) = crc(A) * x^(8 |B|) + crc(B)</c> modulo the polynomial (zlib's crc32_combine).
        /// Lets a reader check the CRC of any byte range from a few prefix checksums.
        /// </summary>
        public static uint Combine(uint crcA, uint crcB, long lengthB) => MultiplyModP(PowerOfX8(lengthB), crcA) ^ crcB;

        /// <summary>Product of two polynomials modulo the CRC polynomial, in the reflected bit order (bit 31 = x^0).</summary>
        public static uint MultiplyModP(uint a, uint b)
        {
            // Four bits of a at a time (Horner in x^4, from the highest powers, the low bits of a, down to
            // x^0..x^3 in bits 28..31), each nibble selecting its multiples of b by 1, x, x^2, x^3 with masks.
            uint b1 = TimesX(b), b2 = TimesX(b1), b3 = TimesX(b2);
            uint[] times4 = TimesX4;
            uint p = 0;
            for (int shift = 0; shift < 32; shift += 4)
            {
                uint v = a >> shift;
                p = (p >> 4) ^ times4[(int)(p & 0xFu)]
                    ^ (b & (0u - ((v >> 3) & 1u))) ^ (b1 & (0u - ((v >> 2) & 1u)))
                    ^ (b2 & (0u - ((v >> 1) & 1u))) ^ (b3 & (0u - (v & 1u)));
            }
            return p;
        }

        static uint TimesX(uint v) => (v >> 1) ^ ((v & 1u) != 0 ? ReflectedPolynomial : 0u);

        // times x^4 = (p >> 4) ^ TimesX4[p & 15]: the four highest powers wrap around through the polynomial.
        static readonly uint[] TimesX4 = BuildTimesX4();

        static uint[] BuildTimesX4()
        {
            var t = new uint[16];
            for (uint k = 0; k < 16; k++) t[k] = TimesX(TimesX(TimesX(TimesX(k))));
            return t;
        }

        /// <summary><c>x^(8 n) mod P</c>: shifting a checksum over n zero bytes. Two table lookups and one product for n below 2^25.</summary>
        public static uint PowerOfX8(long n)
        {
            if (n < 0) throw new ArgumentOutOfRangeException(nameof(n));
            uint[] lo = Powers.Low, hi = Powers.High;
            if (n < (long)Powers.LowCount * Powers.HighCount)
                return MultiplyModP(lo[n & (Powers.LowCount - 1)], hi[n >> Powers.LowBits]);
            // Longer than any chunk: square-and-multiply.
            uint result = 1u << 31, power = lo[1];
            for (; n != 0; n >>= 1, power = MultiplyModP(power, power))
                if ((n & 1) != 0) result = MultiplyModP(result, power);
            return result;
        }

        /// <summary>x^(8k) for k below 2^12 and x^(8 * 2^12 k) for k below 2^13, built on first use (48 KB).</summary>
        static class Powers
        {
            public const int LowBits = 12, LowCount = 1 << LowBits, HighCount = 1 << 13;
            public static readonly uint[] Low = new uint[LowCount];
            public static readonly uint[] High = new uint[HighCount];

            static Powers()
            {
                uint[] table = Table;
                uint p = 1u << 31;  // x^0
                for (int k = 0; k < LowCount; k++)
                {
                    Low[k] = p;
                    p = table[p & 0xFFu] ^ (p >> 8);  // times x^8: the register stepping over a zero byte
                }
                uint step = p, q = 1u << 31;  // step = x^(8 * 2^12)
                for (int k = 0; k < HighCount; k++)
                {
                    High[k] = q;
                    q = MultiplyModP(q, step);
                }
            }
        }
    }
}
