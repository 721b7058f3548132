using System;
using System.Buffers.Binary;

namespace EgoMDM.Core
{
    /// <summary>
    /// Encodes and decodes the remote-player messages (network-format.md, the byte layout): a
    /// <see cref="PlayerMessageKind.Frame"/> of <see cref="FrameSize"/> bytes per device frame, and a
    /// <see cref="PlayerMessageKind.Body"/> of <see cref="BodySize"/> bytes with the player's rest skeleton.
    /// Transport-agnostic (spans of bytes in and out), allocation-free and exception-free: a refused message returns
    /// its <see cref="PlayerMessageError"/>.
    /// <para>Quantisation: positions in <see cref="PositionStep"/> fixed point, the head's (24 bits a component)
    /// from the tracking space's origin, each controller's (16 bits) from the decoded head position; rotations by
    /// <see cref="SmallestThree"/>; the time in <see cref="TimeStep"/> units, 24 bits, wrapping.</para>
    /// <para>What cannot be sent is sent as not valid, never as a wrong value: a position that is not finite or out
    /// of range (the head beyond <see cref="MaxHeadCoordinate"/> from the origin on an axis, a controller beyond
    /// <see cref="MaxControllerOffset"/> from the head: not in a hand) goes with its Position flag cleared; a rotation
    /// that is not finite or of zero length goes as identity with its Rotation flag cleared.</para>
    /// </summary>
    public static class PlayerMessage
    {
        /// <summary>The format version this build writes and reads (the high nibble of byte 0).</summary>
        public const int Version = 1;
        public const int FrameSize = 43;
        public const int BodySize = 130;
        /// <summary>The largest message: a receive buffer of this size takes any of them.</summary>
        public const int MaxSize = BodySize;

        /// <summary>Position quantum (m): 0.1 mm.</summary>
        public const double PositionStep = 1e-4;
        /// <summary>Time quantum (s): 100 microseconds.</summary>
        public const double TimeStep = 1e-4;
        /// <summary>Time codes wrap at 2^24 (every 1677.7216 s).</summary>
        public const uint TimeModulus = 1u << 24;

        const int HeadMaxCode = (1 << 23) - 1;
        const int OffsetMaxCode = short.MaxValue;
        /// <summary>Largest head coordinate sent (m, per axis).</summary>
        public const double MaxHeadCoordinate = HeadMaxCode * PositionStep;
        /// <summary>Largest controller offset from the head sent (m, per axis).</summary>
        public const double MaxControllerOffset = OffsetMaxCode * PositionStep;

        const int ConnectedBit = 1, TrackedBit = 2, PositionBit = 4, RotationBit = 8;
        const int ReservedFlags = 0xF000;

        /// <summary>The time code of a time on the sender's clock (s): rounded to <see cref="TimeStep"/>, modulo
        /// 2^24. A non-finite time gives 0.</summary>
        public static uint TimeOf(double seconds)
        {
            if (double.IsNaN(seconds) || double.IsInfinity(seconds)) return 0;
            double ticks = Math.Floor(seconds / TimeStep + 0.5);
            double m = ticks - Math.Floor(ticks / TimeModulus) * TimeModulus;
            uint code = (uint)m;
            return code >= TimeModulus ? 0u : code;
        }

        /// <summary>Signed difference <c>a - b</c> of two time codes (in <see cref="TimeStep"/> units), taking the
        /// shorter way round the wrap: within +-838.8 s.</summary>
        public static int TimeDifference(uint a, uint b)
        {
            int d = (int)((a - b) & (TimeModulus - 1));
            return d >= (int)(TimeModulus / 2) ? d - (int)TimeModulus : d;
        }

        /// <summary>The size of a message of the kind in <paramref name="message"/>'s first byte, or 0 when that
        /// byte is not a kind of this version (for a transport that packs several messages in one packet).</summary>
        public static int SizeOf(ReadOnlySpan<byte> message)
        {
            if (message.Length == 0 || message[0] >> 4 != Version) return 0;
            return SizeOf((PlayerMessageKind)(message[0] & 0x0F));
        }

        public static int SizeOf(PlayerMessageKind kind) =>
            kind == PlayerMessageKind.Frame ? FrameSize : kind == PlayerMessageKind.Body ? BodySize : 0;

        /// <summary>Writes a frame message into <paramref name="destination"/>; returns the bytes written
        /// (<see cref="FrameSize"/>), or 0 when the span is shorter.</summary>
        public static int WriteFrame(in PlayerFrame frame, Span<byte> destination)
        {
            if (destination.Length < FrameSize) return 0;
            Span<byte> d = destination.Slice(0, FrameSize);
            d[0] = Header(PlayerMessageKind.Frame);
            BinaryPrimitives.WriteUInt16LittleEndian(d.Slice(1), frame.sequence);
            WriteU24(d, 3, frame.time & (TimeModulus - 1));

            int flags = 0;
            // The anchor the controllers are sent from: the head's position whenever it can be sent, flag or not.
            bool headFits = TryCode(frame.head.position, 0.0, 0.0, 0.0, HeadMaxCode, out int hx, out int hy, out int hz);
            if (!headFits) hx = hy = hz = 0;
            WriteI24(d, 8, hx); WriteI24(d, 11, hy); WriteI24(d, 14, hz);
            double ax = hx * PositionStep, ay = hy * PositionStep, az = hz * PositionStep;
            flags |= DeviceFlags(frame.head, headFits);
            for (int c = 1; c <= 2; c++)
            {
                DeviceReading r = frame[c];
                bool fits = TryCode(r.position, ax, ay, az, OffsetMaxCode, out int ox, out int oy, out int oz);
                if (!fits) ox = oy = oz = 0;
                int at = 17 + 6 * (c - 1);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at), (short)ox);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at + 2), (short)oy);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at + 4), (short)oz);
                flags |= DeviceFlags(r, fits) << (4 * c);
            }
            BinaryPrimitives.WriteUInt16LittleEndian(d.Slice(6), (ushort)flags);
            for (int i = 0; i < 3; i++)
            {
                Quat q = frame[i].rotation;
                BinaryPrimitives.WriteUInt32LittleEndian(d.Slice(29 + 4 * i), RotationSendable(q) ? SmallestThree.Pack(q) : SmallestThree.Pack(Quat.Identity));
            }
            BinaryPrimitives.WriteUInt16LittleEndian(d.Slice(FrameSize - 2), Crc16.Compute(d.Slice(0, FrameSize - 2)));
            return FrameSize;
        }

        /// <summary>Writes a body message (the rest offsets o_1..o_21 of <paramref name="shape"/>) with its
        /// revision; returns the bytes written (<see cref="BodySize"/>), or 0 when the span is shorter, the shape is
        /// not valid or an offset is beyond <see cref="MaxControllerOffset"/> on an axis.</summary>
        public static int WriteBody(in BodyShape shape, byte revision, Span<byte> destination)
        {
            if (destination.Length < BodySize || !shape.IsValid) return 0;
            Span<byte> d = destination.Slice(0, BodySize);
            d[0] = Header(PlayerMessageKind.Body);
            d[1] = revision;
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                if (!TryCode(shape[j], 0.0, 0.0, 0.0, OffsetMaxCode, out int x, out int y, out int z)) return 0;
                int at = 2 + 6 * (j - 1);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at), (short)x);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at + 2), (short)y);
                BinaryPrimitives.WriteInt16LittleEndian(d.Slice(at + 4), (short)z);
            }
            BinaryPrimitives.WriteUInt16LittleEndian(d.Slice(BodySize - 2), Crc16.Compute(d.Slice(0, BodySize - 2)));
            return BodySize;
        }

        /// <summary>Checks a message's framing (length, version, kind, checksum) and returns its kind; nothing is
        /// decoded. <see cref="PlayerMessageError.None"/> means <see cref="TryReadFrame"/> or
        /// <see cref="TryReadBody"/> may still refuse the values.</summary>
        public static PlayerMessageError Check(ReadOnlySpan<byte> message, out PlayerMessageKind kind)
        {
            kind = 0;
            if (message.Length == 0) return PlayerMessageError.Truncated;
            if (message[0] >> 4 != Version) return PlayerMessageError.WrongVersion;
            kind = (PlayerMessageKind)(message[0] & 0x0F);
            int size = SizeOf(kind);
            if (size == 0) return PlayerMessageError.UnknownKind;
            if (message.Length < size) return PlayerMessageError.Truncated;
            if (message.Length > size) return PlayerMessageError.Oversized;
            ushort crc = BinaryPrimitives.ReadUInt16LittleEndian(message.Slice(size - 2));
            return Crc16.Compute(message.Slice(0, size - 2)) == crc ? PlayerMessageError.None : PlayerMessageError.BadChecksum;
        }

        /// <summary>Decodes a frame message. Readings come back normalised: rotations unit, timestamps 0.</summary>
        public static PlayerMessageError TryReadFrame(ReadOnlySpan<byte> message, out PlayerFrame frame)
        {
            frame = default;
            PlayerMessageError e = Check(message, out PlayerMessageKind kind);
            if (e != PlayerMessageError.None) return e;
            if (kind != PlayerMessageKind.Frame) return PlayerMessageError.UnknownKind;
            int flags = BinaryPrimitives.ReadUInt16LittleEndian(message.Slice(6));
            if ((flags & ReservedFlags) != 0) return PlayerMessageError.InvalidValue;
            frame.sequence = BinaryPrimitives.ReadUInt16LittleEndian(message.Slice(1));
            frame.time = ReadU24(message, 3);
            int hx = ReadI24(message, 8), hy = ReadI24(message, 11), hz = ReadI24(message, 14);
            for (int i = 0; i < 3; i++)
            {
                int f = (flags >> (4 * i)) & 0xF;
                long ox = 0, oy = 0, oz = 0;
                if (i > 0)
                {
                    int at = 17 + 6 * (i - 1);
                    ox = BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at));
                    oy = BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at + 2));
                    oz = BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at + 4));
                }
                if (!SmallestThree.TryUnpack(BinaryPrimitives.ReadUInt32LittleEndian(message.Slice(29 + 4 * i)), out Quat q))
                {
                    frame = default;
                    return PlayerMessageError.InvalidValue;
                }
                frame[i] = new DeviceReading
                {
                    connected = (f & ConnectedBit) != 0,
                    isTracked = (f & TrackedBit) != 0,
                    trackingState = ((f & PositionBit) != 0 ? DeviceTrackingFlags.Position : 0)
                        | ((f & RotationBit) != 0 ? DeviceTrackingFlags.Rotation : 0),
                    position = new Vec3((float)((hx + ox) * PositionStep), (float)((hy + oy) * PositionStep), (float)((hz + oz) * PositionStep)),
                    rotation = q,
                    timestamp = 0,
                };
            }
            return PlayerMessageError.None;
        }

        /// <summary>Decodes a body message: the rest skeleton and its revision.</summary>
        public static PlayerMessageError TryReadBody(ReadOnlySpan<byte> message, out BodyShape shape, out byte revision)
        {
            shape = default;
            revision = 0;
            PlayerMessageError e = Check(message, out PlayerMessageKind kind);
            if (e != PlayerMessageError.None) return e;
            if (kind != PlayerMessageKind.Body) return PlayerMessageError.UnknownKind;
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                int at = 2 + 6 * (j - 1);
                shape[j] = new Vec3(
                    (float)(BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at)) * PositionStep),
                    (float)(BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at + 2)) * PositionStep),
                    (float)(BinaryPrimitives.ReadInt16LittleEndian(message.Slice(at + 4)) * PositionStep));
            }
            if (!shape.IsValid)
            {
                shape = default;
                return PlayerMessageError.InvalidValue;
            }
            revision = message[1];
            return PlayerMessageError.None;
        }

        static byte Header(PlayerMessageKind kind) => (byte)((Version << 4) | (int)kind);

        static int DeviceFlags(in DeviceReading r, bool positionFits)
        {
            int f = 0;
            if (r.connected) f |= ConnectedBit;
            if (r.isTracked) f |= TrackedBit;
            if ((r.trackingState & DeviceTrackingFlags.Position) != 0 && positionFits) f |= PositionBit;
            if ((r.trackingState & DeviceTrackingFlags.Rotation) != 0 && RotationSendable(r.rotation)) f |= RotationBit;
            return f;
        }

        static bool RotationSendable(Quat q) => q.IsFinite && q.LengthSquared > 1e-12f && !float.IsInfinity(q.LengthSquared);

        /// <summary>Fixed-point codes of <c>p - anchor</c>; false when p is not finite or a code exceeds
        /// <paramref name="max"/>.</summary>
        static bool TryCode(Vec3 p, double ax, double ay, double az, int max, out int x, out int y, out int z)
        {
            x = y = z = 0;
            if (!p.IsFinite) return false;
            double cx = Math.Floor((p.x - ax) / PositionStep + 0.5);
            double cy = Math.Floor((p.y - ay) / PositionStep + 0.5);
            double cz = Math.Floor((p.z - az) / PositionStep + 0.5);
            if (!(Math.Abs(cx) <= max && Math.Abs(cy) <= max && Math.Abs(cz) <= max)) return false;
            x = (int)cx; y = (int)cy; z = (int)cz;
            return true;
        }

        static void WriteU24(Span<byte> d, int at, uint v)
        {
            d[at] = (byte)v; d[at + 1] = (byte)(v >> 8); d[at + 2] = (byte)(v >> 16);
        }

        static void WriteI24(Span<byte> d, int at, int v) => WriteU24(d, at, (uint)v & 0xFFFFFF);

        static uint ReadU24(ReadOnlySpan<byte> d, int at) => d[at] | ((uint)d[at + 1] << 8) | ((uint)d[at + 2] << 16);

        static int ReadI24(ReadOnlySpan<byte> d, int at) => ((int)(ReadU24(d, at) << 8)) >> 8;
    }
}
