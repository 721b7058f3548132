namespace EgoMDM.Core
{
    /// <summary>Constants of the .egosession layout; Documentation~/session-format.md is the specification.</summary>
    internal static class SessionFormat
    {
        public const string FileExtension = ".egosession";

        /// <summary>"EGOSESS\0".</summary>
        public static readonly byte[] Magic = { 0x45, 0x47, 0x4F, 0x53, 0x45, 0x53, 0x53, 0x00 };

        public const ushort MajorVersion = 1;
        public const ushort MinorVersion = 0;
        public const int HeaderSize = 16;

        /// <summary>The bytes "CHNK" read as a little-endian u32.</summary>
        public const uint ChunkSync = 0x4B4E4843u;
        public const int ChunkHeaderSize = 16;
        /// <summary>Header plus trailing CRC: a chunk is this many bytes plus its payload.</summary>
        public const int ChunkOverhead = 20;
        /// <summary>Bounds what a corrupted length field can make the reader allocate or skip.</summary>
        public const int MaxPayloadLength = 16 * 1024 * 1024;

        // Four ASCII characters read as little-endian u32.
        public const uint TypeMeta = 0x4154454Du;  // "META"
        public const uint TypeDevices = 0x53564544u;  // "DEVS"
        public const uint TypeBody = 0x59444F42u;  // "BODY"
        public const uint TypeEnd = 0x20444E45u;  // "END "

        public const int SampleRecordSize = 38;
        public const int JointCount = 22;
        /// <summary>f64 time, root position, 22 joint positions, 22 local rotations.</summary>
        public const int BodyRecordSize = 8 + 12 + JointCount * 12 + JointCount * 16;
        /// <summary>u32 record count + u16 record size in front of DEVS and BODY records.</summary>
        public const int RecordTableHeaderSize = 6;
        public const int MaxDevices = 8;

        /// <summary>
        /// Physical bounds of the values a reader accepts (session-format.md, "Reading and damage"): a record
        /// beyond them is dropped as damage. Positions per axis in metres (float32 keeps 1 mm there), timestamps
        /// in seconds either side of zero (about 115 days).
        /// </summary>
        public const float MaxAbsPosition = 1e4f;
        public const double MaxAbsTimestamp = 1e7;

        public const int DefaultSamplesPerChunk = 256;
        public const int DefaultFramesPerChunk = 60;

        /// <summary>Printable form of a chunk type for messages ("DEVS").</summary>
        public static string TypeName(uint type)
        {
            var c = new char[4];
            for (int i = 0; i < 4; i++)
            {
                byte b = (byte)(type >> (8 * i));
                c[i] = b >= 0x20 && b < 0x7F ? (char)b : '?';
            }
            return new string(c);
        }
    }
}
