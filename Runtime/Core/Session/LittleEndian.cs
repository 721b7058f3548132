using System;
using System.Buffers.Binary;

namespace EgoMDM.Core
{
    /// <summary>
    /// Little-endian field access for the session format, independent of the machine's byte order
    /// (BinaryPrimitives lacks float overloads on netstandard2.1, hence the bit casts).
    /// </summary>
    internal static class LittleEndian
    {
        public static void WriteU16(Span<byte> d, int at, ushort v) => BinaryPrimitives.WriteUInt16LittleEndian(d.Slice(at), v);
        public static void WriteU32(Span<byte> d, int at, uint v) => BinaryPrimitives.WriteUInt32LittleEndian(d.Slice(at), v);
        public static void WriteF32(Span<byte> d, int at, float v) => BinaryPrimitives.WriteInt32LittleEndian(d.Slice(at), BitConverter.SingleToInt32Bits(v));
        public static void WriteF64(Span<byte> d, int at, double v) => BinaryPrimitives.WriteInt64LittleEndian(d.Slice(at), BitConverter.DoubleToInt64Bits(v));

        public static void WriteVec3(Span<byte> d, int at, Vec3 v)
        {
            WriteF32(d, at, v.x);
            WriteF32(d, at + 4, v.y);
            WriteF32(d, at + 8, v.z);
        }

        public static void WriteQuat(Span<byte> d, int at, Quat q)
        {
            WriteF32(d, at, q.x);
            WriteF32(d, at + 4, q.y);
            WriteF32(d, at + 8, q.z);
            WriteF32(d, at + 12, q.w);
        }

        public static ushort ReadU16(ReadOnlySpan<byte> d, int at) => BinaryPrimitives.ReadUInt16LittleEndian(d.Slice(at));
        public static uint ReadU32(ReadOnlySpan<byte> d, int at) => BinaryPrimitives.ReadUInt32LittleEndian(d.Slice(at));
        public static float ReadF32(ReadOnlySpan<byte> d, int at) => BitConverter.Int32BitsToSingle(BinaryPrimitives.ReadInt32LittleEndian(d.Slice(at)));
        public static double ReadF64(ReadOnlySpan<byte> d, int at) => BitConverter.Int64BitsToDouble(BinaryPrimitives.ReadInt64LittleEndian(d.Slice(at)));
        public static Vec3 ReadVec3(ReadOnlySpan<byte> d, int at) => new Vec3(ReadF32(d, at), ReadF32(d, at + 4), ReadF32(d, at + 8));
        public static Quat ReadQuat(ReadOnlySpan<byte> d, int at) => new Quat(ReadF32(d, at), ReadF32(d, at + 4), ReadF32(d, at + 8), ReadF32(d, at + 12));
    }
}
