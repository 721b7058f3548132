using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// CRC-16/CCITT-FALSE (polynomial 0x1021, initial 0xFFFF, no reflection, no final xor): the remote-player
    /// messages' checksum. Bitwise rather than table-driven: messages are tens of bytes, and a Burst job cannot read
    /// a managed static table.
    /// </summary>
    public static class Crc16
    {
        public static ushort Compute(ReadOnlySpan<byte> data)
        {
            uint crc = 0xFFFF;
            for (int i = 0; i < data.Length; i++)
            {
                crc ^= (uint)data[i] << 8;
                for (int b = 0; b < 8; b++)
                    crc = (crc & 0x8000) != 0 ? (crc << 1) ^ 0x1021 : crc << 1;
                crc &= 0xFFFF;
            }
            return (ushort)crc;
        }
    }
}
