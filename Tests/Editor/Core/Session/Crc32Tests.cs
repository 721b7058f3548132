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

        /// <summary>zlib's bit-at-a-time product modulo the polynomial (reflected, bit 31 = x^0): the reference.</summary>
        static uint BitwiseMultiply(uint a, uint b)
        {
            uint p = 0;
            for (uint m = 1u << 31; m != 0; m >>= 1)
            {
                if ((a & m) != 0) p ^= b;
                b = (b & 1u) != 0 ? (b >> 1) ^ 0xEDB88320u : b >> 1;
            }
            return p;
        }

        [Test]
        public void MultiplicationMatchesTheBitwiseProduct()
        {
            var rng = new Pcg32(11);
            Assert.AreEqual(0x12345678u, Crc32.MultiplyModP(1u << 31, 0x12345678u), "times x^0");
            for (int n = 0; n < 2000; n++)
            {
                uint a = rng.NextUInt(), b = rng.NextUInt();
                Assert.AreEqual(BitwiseMultiply(a, b), Crc32.MultiplyModP(a, b), $"{a:X8} * {b:X8}");
            }
        }

        [Test]
        public void PowersOfXMatchStepsOverZeroBytes()
        {
            // x^(8n) is the state change of n zero bytes fed to a register starting at x^0 (bit 31), without pre/post XOR.
            uint p = 1u << 31;
            var zero = new byte[1];
            for (int n = 0; n < 5000; n++)
            {
                Assert.AreEqual(p, Crc32.PowerOfX8(n), "n = " + n);
                p = Crc32.Append(p, zero);
            }
            var rng = new Pcg32(13);
            for (int k = 0; k < 200; k++)
            {
                long n = rng.NextUInt() % (1u << 26);  // both table ranges and the square-and-multiply fallback
                uint expected = 1u << 31, power = Crc32.PowerOfX8(1);
                for (long m = n; m != 0; m >>= 1, power = BitwiseMultiply(power, power))
                    if ((m & 1) != 0) expected = BitwiseMultiply(expected, power);
                Assert.AreEqual(expected, Crc32.PowerOfX8(n), "n = " + n);
            }
        }

        [Test]
        public void CombineEqualsTheChecksumOfTheConcatenation()
        {
            var rng = new Pcg32(17);
            var data = new byte[70000];
            for (int i = 0; i < data.Length; i++) data[i] = (byte)rng.NextUInt();
            for (int k = 0; k < 300; k++)
            {
                int split = (int)(rng.NextUInt() % (uint)data.Length);
                int end = split + (int)(rng.NextUInt() % (uint)(data.Length - split + 1));
                uint a = Crc32.Compute(new ReadOnlySpan<byte>(data, 0, split));
                uint b = Crc32.Compute(new ReadOnlySpan<byte>(data, split, end - split));
                Assert.AreEqual(BitwiseCrc(Slice(data, 0, end)), Crc32.Combine(a, b, end - split), $"split {split}, end {end}");
            }
        }

        static byte[] Slice(byte[] data, int start, int length)
        {
            var s = new byte[length];
            Array.Copy(data, start, s, 0, length);
            return s;
        }
    }
}
