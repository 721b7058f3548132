using System;
using System.Text;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class Crc32Tests
    {
        /// <summary>The polynomial division bit by bit, without a table: an independent reference.</summary>
        static uint BitwiseCrc(byte[] data)
        {
            uint c = 0xFFFFFFFFu;
            foreach (byte b in data)
            {
                c ^= b;
                for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (uint)-(int)(c & 1u));
            }
            return ~c;
        }

        [Test]
        public void CheckValueOfTheIeeeCrc()
        {
            Assert.AreEqual(0xCBF43926u, Crc32.Compute(Encoding.ASCII.GetBytes("123456789")));
        }

        [Test]
        public void KnownValues()
        {
            Assert.AreEqual(0u, Crc32.Compute(ReadOnlySpan<byte>.Empty));
            Assert.AreEqual(0xE8B7BE43u, Crc32.Compute(Encoding.ASCII.GetBytes("a")));
            Assert.AreEqual(0x414FA339u, Crc32.Compute(Encoding.ASCII.GetBytes("The quick brown fox jumps over the lazy dog")));
        }

        [Test]
        public void TableMatchesBitwiseDivisionOnRandomData()
        {
            var rng = new Pcg32(7);
            for (int n = 0; n < 300; n++)
            {
                var data = new byte[n];
                for (int i = 0; i < n; i++) data[i] = (byte)rng.NextUInt();
                Assert.AreEqual(BitwiseCrc(data), Crc32.Compute(data), "length " + n);
            }
        }

        [Test]
        public void PiecewiseAppendEqualsOneShot()
        {
            byte[] data = Encoding.UTF8.GetBytes("a recorded session, written chunk by chunk");
            for (int split = 0; split <= data.Length; split++)
            {
                uint s = Crc32.Append(Crc32.Start, new ReadOnlySpan<byte>(data, 0, split));
                s = Crc32.Append(s, new ReadOnlySpan<byte>(data, split, data.Length - split));
                Assert.AreEqual(Crc32.Compute(data), Crc32.Finish(s));
            }
        }

        [Test]
        public void DetectsEverySingleBitFlip()
        {
            byte[] data = Encoding.ASCII.GetBytes("123456789abcdef");
            uint good = Crc32.Compute(data);
            for (int bit = 0; bit < data.Length * 8; bit++)
            {
                data[bit >> 3] ^= (byte)(1 << (bit & 7));
                Assert.AreNotEqual(good, Crc32.Compute(data));
                data[bit >> 3] ^= (byte)(1 << (bit & 7));
            }
        }
    }
}
