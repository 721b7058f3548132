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
    }
}
