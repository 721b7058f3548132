using System;
using System.Buffers.Binary;
using System.Diagnostics;
using EgoMDM.Core;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// <c>-- --session-resync</c>: time to read a good session against hostile files of the same size (fake chunk
    /// headers with bad CRCs), at 1, 4 and 16 MB. Resynchronisation must be linear: hostile reads cost about what
    /// good ones do, at every size.
    /// </summary>
    public static class SessionResyncMeasure
    {
        public static void Run()
        {
            Console.WriteLine($"{"file",-44} {"MB",4} {"min ms",9} {"median ms",10}  work");
            foreach (int mb in new[] { 1, 4, 16 })
            {
                int size = mb << 20;
                Report("good (DEVS chunks of 256 samples)", mb, GoodFile(size));
                Report("fake DEVS headers, lengths to the end, bad CRC", mb, LongFakes(size));
                Report("overlapping fake headers every 8 bytes", mb, DenseFakes(size));
            }
        }

        static void Report(string name, int mb, byte[] data)
        {
            SessionReadResult r = SessionReader.Read(data);  // warm-up, and the work counts
            int runs = mb >= 16 ? 5 : 9;
            var ms = new double[runs];
            for (int i = 0; i < runs; i++)
            {
                long t0 = Stopwatch.GetTimestamp();
                SessionReader.Read(data);
                ms[i] = (Stopwatch.GetTimestamp() - t0) * 1000.0 / Stopwatch.Frequency;
            }
            Array.Sort(ms);
            Console.WriteLine($"{name,-44} {mb,4} {ms[0],9:F1} {ms[runs / 2],10:F1}  {r.Statistics}, {r.Damage.Count} findings");
        }

        /// <summary>A clean recording of about <paramref name="size"/> bytes: device samples only.</summary>
        public static byte[] GoodFile(int size)
        {
            int n = size / SessionFormat.SampleRecordSize;
            var s = new Session { metadata = SessionMetadata.ForHeadAndControllers(72f), samples = new DeviceSample[n] };
            for (int i = 0; i < n; i++)
                s.samples[i] = new DeviceSample(i % 3, new DevicePose(new Vec3(0.1f * (i % 7), 1.6f, 0.001f * i), Quat.Identity, true, i / 216.0));
            return SessionWriter.ToBytes(s);
        }

        static byte[] Prefix(int size, out int free)
        {
            byte[] head = SessionWriter.ToBytes(new Session { metadata = SessionMetadata.ForHeadAndControllers(72f), samples = new DeviceSample[0] });
            var data = new byte[size];
            // Header and META only (the END chunk is dropped): what follows is hostile.
            int keep = head.Length - (SessionFormat.ChunkOverhead + 8);
            Array.Copy(head, data, keep);
            free = keep;
            return data;
        }

        /// <summary>Back-to-back 16-byte headers, each claiming a payload up to near the end of the file, all CRCs wrong.</summary>
        public static byte[] LongFakes(int size)
        {
            byte[] data = Prefix(size, out int at);
            for (uint seq = 1; at + SessionFormat.ChunkHeaderSize <= size; at += SessionFormat.ChunkHeaderSize, seq++)
            {
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at), SessionFormat.ChunkSync);
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at + 4), SessionFormat.TypeDevices);
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at + 8), seq);
                long room = size - at - SessionFormat.ChunkOverhead - 64;
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at + 12), (uint)Math.Max(0, Math.Min(room, SessionFormat.MaxPayloadLength)));
            }
            return data;
        }

        /// <summary>"CHNK" and a small length in turn: a header starts every 8 bytes, each overlapping the next.</summary>
        public static byte[] DenseFakes(int size)
        {
            byte[] data = Prefix(size, out int free);
            for (int at = free; at + 8 <= size; at += 8)
            {
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at), SessionFormat.ChunkSync);
                BinaryPrimitives.WriteUInt32LittleEndian(data.AsSpan(at + 4), 40);
            }
            return data;
        }
    }
}
