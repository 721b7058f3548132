using System;
using System.Collections.Generic;
using System.IO;
using System.Text;

namespace EgoMDM.Core
{
    /// <summary>
    /// Reads a .egosession (session-format.md). Damaged input never raises: every problem becomes a
    /// <see cref="SessionDamage"/> and every intact chunk before and after it is recovered. Only input that is not
    /// a session at all (wrong magic, unknown major version) raises <see cref="SessionFormatException"/>.
    /// </summary>
    public static class SessionReader
    {
        public static SessionReadResult ReadFile(string path) => Read(File.ReadAllBytes(path));

        public static SessionReadResult Read(ReadOnlySpan<byte> data)
        {
            var state = new ReadState();
            CheckMagic(data);
            ushort minor = ReadHeader(data, state);
            var crc = new RangeCrc(data);
            long pos = SessionFormat.HeaderSize;
            long expectedSequence = 0;
            bool afterLoss = false;

            while (pos < data.Length)
            {
                if (state.sawEnd)
                {
                    state.AddUntimed(SessionDamageKind.TrailingData, pos, data.Length - pos, -1,
                        $"{data.Length - pos} bytes after the END chunk ignored", 0, -1, -1);
                    break;
                }
                if (TryChunk(data, pos, ref crc, out uint type, out uint sequence, out int length, out SessionDamageKind failure))
                {
                    // After a lost chunk the next one should carry the lost number + 1; only a larger jump means more loss.
                    bool expected = sequence == expectedSequence || (afterLoss && sequence == expectedSequence + 1);
                    if (!expected)
                        state.Add(SessionDamageKind.SequenceGap, pos, 0, sequence,
                            $"chunk sequence {sequence}, expected {expectedSequence}" + (sequence > expectedSequence ? $": chunks {expectedSequence}..{sequence - 1} lost" : ": out of order"));
                    expectedSequence = (long)sequence + 1;
                    afterLoss = false;
                    bool used = Dispatch(data.Slice((int)pos + SessionFormat.ChunkHeaderSize, length), type, sequence, pos, state);
                    state.chunks.Add(new SessionChunkInfo(pos, type, sequence, length, used));
                    pos += SessionFormat.ChunkOverhead + length;
                    continue;
                }

                string why = Explain(data, pos, ref crc, failure, type, sequence, length);
                long next = FindNextChunk(data, pos + 1, ref crc);
                long lost = (next < 0 ? data.Length : next) - pos;
                string tail = next < 0 ? $"; nothing readable in the last {lost} bytes" : $"; skipped {lost} bytes, resumed at byte {next}";
                ClaimedContent(data, pos, failure, type, length, out uint claimedType, out long claimedSamples, out long claimedFrames);
                state.Add(failure, pos, lost, expectedSequence, why + tail, claimedType, claimedSamples, claimedFrames);
                if (next < 0) break;
                afterLoss = true;
                pos = next;
            }

            return state.Finish(data.Length, minor, new SessionReadStatistics(crc.bytesChecksummed, crc.rangeChecks, crc.syncCandidates));
        }

        static void CheckMagic(ReadOnlySpan<byte> data)
        {
            byte[] magic = SessionFormat.Magic;
            if (data.Length < magic.Length || !data.Slice(0, magic.Length).SequenceEqual(magic))
                throw new SessionFormatException(
                    "not an .egosession file: it does not start with the bytes \"EGOSESS\\0\" (Documentation~/session-format.md)");
        }

        static ushort ReadHeader(ReadOnlySpan<byte> data, ReadState state)
        {
            if (data.Length < SessionFormat.HeaderSize)
            {
                state.AddUntimed(SessionDamageKind.HeaderCorrupt, 0, data.Length, -1,
                    $"file header cut off after {data.Length} of {SessionFormat.HeaderSize} bytes; version 1.0 assumed");
                return 0;
            }
            ushort major = LittleEndian.ReadU16(data, 8), minor = LittleEndian.ReadU16(data, 10);
            if (Crc32.Compute(data.Slice(0, 12)) != LittleEndian.ReadU32(data, 12))
            {
                state.AddUntimed(SessionDamageKind.HeaderCorrupt, 0, SessionFormat.HeaderSize, -1,
                    $"file header CRC wrong (version field reads {major}.{minor}); version 1.0 assumed");
                return 0;
            }
            if (major != SessionFormat.MajorVersion)
                throw new SessionFormatException(
                    $"session format version {major}.{minor} is not supported: this reader knows version {SessionFormat.MajorVersion}.x");
            return minor;
        }

        /// <summary>
        /// Validates the chunk at <paramref name="pos"/>: framing, length bound, file end, CRC. Builds no message
        /// (resynchronisation tries it at every sync marker); <see cref="Explain"/> says why it failed.
        /// </summary>
        static bool TryChunk(ReadOnlySpan<byte> data, long pos, ref RangeCrc crc, out uint type, out uint sequence, out int length,
            out SessionDamageKind failure)
        {
            type = 0; sequence = 0; length = 0;
            failure = SessionDamageKind.TruncatedChunk;
            long available = data.Length - pos;
            int p = (int)pos;
            if (available >= 4 ? LittleEndian.ReadU32(data, p) != SessionFormat.ChunkSync : !IsSyncPrefix(data.Slice(p)))
            {
                failure = SessionDamageKind.BadSync;
                return false;
            }
            if (available < SessionFormat.ChunkHeaderSize) return false;
            type = LittleEndian.ReadU32(data, p + 4);
            sequence = LittleEndian.ReadU32(data, p + 8);
            uint rawLength = LittleEndian.ReadU32(data, p + 12);
            if (rawLength > SessionFormat.MaxPayloadLength)
            {
                failure = SessionDamageKind.BadLength;
                return false;
            }
            length = (int)rawLength;
            if (available < SessionFormat.ChunkOverhead + (long)length) return false;
            uint stored = LittleEndian.ReadU32(data, p + SessionFormat.ChunkHeaderSize + length);
            // From prefix checksums, not from the payload: a file of fake headers each claiming megabytes must
            // cost the same per header as a file of real chunks (session-format.md, "Reading and damage").
            if (stored != crc.Compute(p + 4, p + SessionFormat.ChunkHeaderSize + length))
            {
                failure = SessionDamageKind.CrcMismatch;
                return false;
            }
            return true;
        }

        static bool IsSyncPrefix(ReadOnlySpan<byte> bytes)
        {
            for (int i = 0; i < bytes.Length; i++)
                if (bytes[i] != (byte)(SessionFormat.ChunkSync >> (8 * i))) return false;
            return true;
        }

        /// <summary>Why <see cref="TryChunk"/> refused the chunk at <paramref name="pos"/>, in words.</summary>
        static string Explain(ReadOnlySpan<byte> data, long pos, ref RangeCrc crc, SessionDamageKind failure, uint type, uint sequence, int length)
        {
            long available = data.Length - pos;
            int p = (int)pos;
            switch (failure)
            {
                case SessionDamageKind.BadSync:
                    return "no chunk sync marker \"CHNK\" where a chunk should start";
                case SessionDamageKind.BadLength:
                    return $"payload length {LittleEndian.ReadU32(data, p + 12)} over the limit of {SessionFormat.MaxPayloadLength}";
                case SessionDamageKind.CrcMismatch:
                    uint stored = LittleEndian.ReadU32(data, p + SessionFormat.ChunkHeaderSize + length);
                    uint actual = crc.Compute(p + 4, p + SessionFormat.ChunkHeaderSize + length);
                    return $"CRC mismatch in chunk {SessionFormat.TypeName(type)} #{sequence} (stored 0x{stored:X8}, computed 0x{actual:X8})";
                default:
                    return available < SessionFormat.ChunkHeaderSize
                        ? $"file ends inside a chunk header ({available} of {SessionFormat.ChunkHeaderSize} bytes)"
                        : $"file ends inside chunk {SessionFormat.TypeName(type)} #{sequence} ({available} of {SessionFormat.ChunkOverhead + length} bytes present)";
            }
        }

        /// <summary>Offset of the next intact chunk at or after <paramref name="from"/>, or -1.</summary>
        static long FindNextChunk(ReadOnlySpan<byte> data, long from, ref RangeCrc crc)
        {
            Span<byte> sync = stackalloc byte[4];
            LittleEndian.WriteU32(sync, 0, SessionFormat.ChunkSync);
            long at = from;
            while (at + SessionFormat.ChunkOverhead <= data.Length)
            {
                int hit = data.Slice((int)at).IndexOf(sync);
                if (hit < 0) return -1;
                at += hit;
                crc.syncCandidates++;
                if (TryChunk(data, at, ref crc, out _, out _, out _, out _)) return at;
                at++;
            }
            return -1;
        }

        /// <summary>
        /// What a failed chunk's header says it held, for the damage report: its type when it names a known one,
        /// and its record count when the record table at the start of its payload agrees with its length.
        /// Nothing of it was read into the session; the counts are the writer's claim.
        /// </summary>
        static void ClaimedContent(ReadOnlySpan<byte> data, long pos, SessionDamageKind failure, uint type, int length,
            out uint claimedType, out long samples, out long frames)
        {
            claimedType = 0; samples = -1; frames = -1;
            if (failure == SessionDamageKind.BadSync || data.Length - pos < SessionFormat.ChunkHeaderSize) return;
            switch (type)
            {
                case SessionFormat.TypeMeta:
                case SessionFormat.TypeEnd:
                    claimedType = type; samples = 0; frames = 0;
                    return;
                case SessionFormat.TypeDevices:
                case SessionFormat.TypeBody:
                    claimedType = type;
                    break;
                default:
                    return;
            }
            if (failure == SessionDamageKind.BadLength) return;
            int at = (int)pos + SessionFormat.ChunkHeaderSize;
            if (data.Length - at < SessionFormat.RecordTableHeaderSize) return;
            uint n = LittleEndian.ReadU32(data, at);
            int size = LittleEndian.ReadU16(data, at + 4);
            int minSize = type == SessionFormat.TypeDevices ? SessionFormat.SampleRecordSize : SessionFormat.BodyRecordSize;
            if (size < minSize || SessionFormat.RecordTableHeaderSize + (long)n * size != length) return;
            if (type == SessionFormat.TypeDevices) { samples = n; frames = 0; }
            else { samples = 0; frames = n; }
        }

        /// <summary>
        /// CRC-32 of any byte range of the file from checksums of its prefixes: one pass over the file (on demand,
        /// as far as the furthest range asked for) leaves the running state every <see cref="Stride"/> bytes, and a
        /// range then costs two short walks from the nearest marks and one <see cref="Crc32.Combine"/>. So
        /// checking a chunk costs the same whatever length its header claims, and resynchronising over any
        /// number of fake headers stays linear in the file size.
        /// </summary>
        ref struct RangeCrc
        {
            const int StrideBits = 3, Stride = 1 << StrideBits;
            readonly ReadOnlySpan<byte> _data;
            readonly uint[] _marks;  // running state after k * Stride bytes
            int _marked;
            public long bytesChecksummed, rangeChecks, syncCandidates;

            public RangeCrc(ReadOnlySpan<byte> data)
            {
                _data = data;
                _marks = new uint[(data.Length >> StrideBits) + 1];
                _marks[0] = Crc32.Start;
                _marked = 1;
                bytesChecksummed = 0; rangeChecks = 0; syncCandidates = 0;
            }

            /// <summary>CRC-32 of bytes [start, end).</summary>
            public uint Compute(int start, int end)
            {
                rangeChecks++;
                uint before = Crc32.Finish(StateAt(start)), upTo = Crc32.Finish(StateAt(end));
                // crc(0..end) = Combine(crc(0..start), crc(start..end), end - start), solved for the last term.
                return upTo ^ Crc32.MultiplyModP(Crc32.PowerOfX8(end - start), before);
            }

            uint StateAt(int pos)
            {
                int mark = pos >> StrideBits;
                while (_marked <= mark)
                {
                    _marks[_marked] = Crc32.Append(_marks[_marked - 1], _data.Slice((_marked - 1) << StrideBits, Stride));
                    bytesChecksummed += Stride;
                    _marked++;
                }
                int from = mark << StrideBits;
                bytesChecksummed += pos - from;
                return Crc32.Append(_marks[mark], _data.Slice(from, pos - from));
            }
        }

        static bool Dispatch(ReadOnlySpan<byte> payload, uint type, uint sequence, long pos, ReadState state)
        {
            long chunkBytes = SessionFormat.ChunkOverhead + payload.Length;
            switch (type)
            {
                case SessionFormat.TypeMeta:
                    if (state.metadata != null)
                    {
                        state.AddUntimed(SessionDamageKind.UnexpectedChunk, pos, chunkBytes, sequence,
                            "a second META chunk; the first one is kept", type);
                        return false;
                    }
                    if (!TryDecodeMetadata(payload, out SessionMetadata meta, out string why))
                    {
                        state.AddUntimed(SessionDamageKind.MalformedPayload, pos, chunkBytes, sequence, "META: " + why, type);
                        return false;
                    }
                    state.metadata = meta;
                    return true;
                case SessionFormat.TypeDevices:
                    return ReadSamples(payload, sequence, pos, state);
                case SessionFormat.TypeBody:
                    return ReadFrames(payload, sequence, pos, state);
                case SessionFormat.TypeEnd:
                    if (payload.Length < 8)
                    {
                        state.AddUntimed(SessionDamageKind.MalformedPayload, pos, chunkBytes, sequence,
                            $"END payload has {payload.Length} bytes, needs 8", type);
                        state.sawEnd = true;
                        return false;
                    }
                    state.sawEnd = true;
                    state.endSamples = LittleEndian.ReadU32(payload, 0);
                    state.endFrames = LittleEndian.ReadU32(payload, 4);
                    state.endOffset = pos;
                    state.endSequence = sequence;
                    return true;
                default:
                    state.skippedUnknown++;
                    return false;
            }
        }

        static bool TryRecordTable(ReadOnlySpan<byte> payload, int minRecordSize, out int count, out int recordSize, out string why)
        {
            count = 0; recordSize = 0;
            if (payload.Length < SessionFormat.RecordTableHeaderSize)
            {
                why = $"payload of {payload.Length} bytes has no record table";
                return false;
            }
            uint n = LittleEndian.ReadU32(payload, 0);
            recordSize = LittleEndian.ReadU16(payload, 4);
            if (recordSize < minRecordSize)
            {
                why = $"record size {recordSize} below {minRecordSize}";
                return false;
            }
            if (SessionFormat.RecordTableHeaderSize + (long)n * recordSize != payload.Length)
            {
                why = $"{n} records of {recordSize} bytes do not fill the {payload.Length}-byte payload";
                return false;
            }
            count = (int)n;
            why = null;
            return true;
        }

        static bool InBounds(double t) => t >= -SessionFormat.MaxAbsTimestamp && t <= SessionFormat.MaxAbsTimestamp;

        static bool InBounds(Vec3 p) =>
            Math.Abs(p.x) <= SessionFormat.MaxAbsPosition && Math.Abs(p.y) <= SessionFormat.MaxAbsPosition
            && Math.Abs(p.z) <= SessionFormat.MaxAbsPosition;

        static bool ReadSamples(ReadOnlySpan<byte> payload, uint sequence, long pos, ReadState state)
        {
            long chunkBytes = SessionFormat.ChunkOverhead + payload.Length;
            if (!TryRecordTable(payload, SessionFormat.SampleRecordSize, out int n, out int size, out string why))
            {
                state.Add(SessionDamageKind.MalformedPayload, pos, chunkBytes, sequence, "DEVS: " + why, SessionFormat.TypeDevices);
                return false;
            }
            int deviceLimit = state.metadata != null ? state.metadata.devices.Count : SessionFormat.MaxDevices;
            for (int i = 0; i < n; i++)
            {
                int device = payload[SessionFormat.RecordTableHeaderSize + i * size];
                if (device >= deviceLimit)
                {
                    state.Add(SessionDamageKind.MalformedPayload, pos, chunkBytes, sequence,
                        $"DEVS: record {i} names device {device}, the session has {deviceLimit}", SessionFormat.TypeDevices, n, 0);
                    return false;
                }
            }
            int dropped = 0, repaired = 0, outOfBounds = 0;
            int firstSample = state.samples.Count;
            for (int i = 0; i < n; i++)
            {
                int at = SessionFormat.RecordTableHeaderSize + i * size;
                var pose = new DevicePose(
                    LittleEndian.ReadVec3(payload, at + 10),
                    LittleEndian.ReadQuat(payload, at + 22),
                    (payload[at + 1] & 1) != 0,
                    LittleEndian.ReadF64(payload, at + 2));
                if (double.IsNaN(pose.timestamp) || double.IsInfinity(pose.timestamp)) { dropped++; continue; }
                // Finite but impossible (a stray exponent): no headset is 10 km away or 4 months into a session.
                if (!InBounds(pose.timestamp) || (pose.position.IsFinite && !InBounds(pose.position))) { outOfBounds++; continue; }
                bool bad = false;
                if (!pose.position.IsFinite) { pose.position = Vec3.Zero; pose.isTracked = false; bad = true; }
                if (!pose.rotation.IsFinite) { pose.rotation = Quat.Identity; bad = true; }
                if (bad) repaired++;
                int device = payload[at];
                state.maxDevice = Math.Max(state.maxDevice, device);
                state.samples.Add(new DeviceSample(device, pose));
            }
            state.recordedSamples += n;
            if (dropped + repaired + outOfBounds > 0)
                state.AddAround(SessionDamageKind.InvalidValues, pos, chunkBytes, sequence,
                    $"DEVS: {dropped} samples with a non-finite timestamp dropped, {repaired} with non-finite position or rotation repaired"
                    + (outOfBounds > 0 ? $", {outOfBounds} with a timestamp or position out of bounds dropped" : ""),
                    SessionFormat.TypeDevices, dropped + outOfBounds, 0, firstSample, state.frameTimes.Count);
            return true;
        }

        static bool ReadFrames(ReadOnlySpan<byte> payload, uint sequence, long pos, ReadState state)
        {
            long chunkBytes = SessionFormat.ChunkOverhead + payload.Length;
            if (!TryRecordTable(payload, SessionFormat.BodyRecordSize, out int n, out int size, out string why))
            {
                state.Add(SessionDamageKind.MalformedPayload, pos, chunkBytes, sequence, "BODY: " + why, SessionFormat.TypeBody);
                return false;
            }
            int dropped = 0, outOfBounds = 0;
            int firstFrame = state.frameTimes.Count;
            const int J = SessionFormat.JointCount;
            Span<Vec3> joints = stackalloc Vec3[J];
            Span<Quat> rotations = stackalloc Quat[J];
            for (int i = 0; i < n; i++)
            {
                int at = SessionFormat.RecordTableHeaderSize + i * size;
                double t = LittleEndian.ReadF64(payload, at);
                Vec3 root = LittleEndian.ReadVec3(payload, at + 8);
                bool ok = !double.IsNaN(t) && !double.IsInfinity(t) && root.IsFinite;
                bool inBounds = InBounds(t) && InBounds(root);
                int p = at + 20;
                for (int j = 0; j < J; j++, p += 12)
                {
                    joints[j] = LittleEndian.ReadVec3(payload, p);
                    ok &= joints[j].IsFinite;
                    inBounds &= InBounds(joints[j]);
                }
                for (int j = 0; j < J; j++, p += 16) { rotations[j] = LittleEndian.ReadQuat(payload, p); ok &= rotations[j].IsFinite; }
                if (!ok) { dropped++; continue; }
                if (!inBounds) { outOfBounds++; continue; }
                state.frameTimes.Add(t);
                state.roots.Add(root);
                for (int j = 0; j < J; j++) { state.joints.Add(joints[j]); state.rotations.Add(rotations[j]); }
            }
            state.recordedFrames += n;
            if (dropped + outOfBounds > 0)
                state.AddAround(SessionDamageKind.InvalidValues, pos, chunkBytes, sequence,
                    $"BODY: {dropped} frames with non-finite values dropped"
                    + (outOfBounds > 0 ? $", {outOfBounds} with a timestamp or position out of bounds dropped" : ""),
                    SessionFormat.TypeBody, 0, dropped + outOfBounds, state.samples.Count, firstFrame);
            return true;
        }

        /// <summary>Bounds-checked cursor over a META payload: running past the end fails instead of throwing.</summary>
        ref struct Cursor
        {
            readonly ReadOnlySpan<byte> _d;
            int _at;
            public bool ok;

            public Cursor(ReadOnlySpan<byte> d) { _d = d; _at = 0; ok = true; }

            bool Take(int n, out int at)
            {
                at = _at;
                if (!ok || _d.Length - _at < n) { ok = false; return false; }
                _at += n;
                return true;
            }

            public byte U8() => Take(1, out int at) ? _d[at] : (byte)0;
            public ushort U16() => Take(2, out int at) ? LittleEndian.ReadU16(_d, at) : (ushort)0;
            public float F32() => Take(4, out int at) ? LittleEndian.ReadF32(_d, at) : 0f;
            public double F64() => Take(8, out int at) ? LittleEndian.ReadF64(_d, at) : 0.0;

            public string Str()
            {
                int n = U16();
                return Take(n, out int at) ? Encoding.UTF8.GetString(_d.Slice(at, n)) : "";
            }
        }

        static bool TryDecodeMetadata(ReadOnlySpan<byte> payload, out SessionMetadata meta, out string why)
        {
            meta = new SessionMetadata();
            var c = new Cursor(payload);
            meta.creationTimeUnix = c.F64();
            meta.userHeight = c.F32();
            meta.bodyFrameRate = c.F32();
            int deviceCount = c.U8();
            if (c.ok && (deviceCount < 1 || deviceCount > SessionFormat.MaxDevices))
            {
                why = $"device count {deviceCount} outside 1..{SessionFormat.MaxDevices}";
                return false;
            }
            for (int i = 0; i < deviceCount && c.ok; i++)
            {
                string name = c.Str();
                meta.devices.Add(new SessionDeviceInfo(name, c.F32()));
            }
            byte hasShape = c.U8();
            if (c.ok && hasShape > 1)
            {
                why = $"body-shape flag {hasShape} is neither 0 nor 1";
                return false;
            }
            if (hasShape == 1)
            {
                meta.restOffsets = new Vec3[SessionFormat.JointCount];
                for (int j = 0; j < SessionFormat.JointCount; j++)
                    meta.restOffsets[j] = new Vec3(c.F32(), c.F32(), c.F32());
            }
            meta.modelHash = c.Str();
            int tagCount = c.U16();
            for (int i = 0; i < tagCount && c.ok; i++)
            {
                string key = c.Str();
                meta.tags.Add(new KeyValuePair<string, string>(key, c.Str()));
            }
            if (!c.ok)
            {
                why = $"fields run past the {payload.Length}-byte payload";
                return false;
            }
            bool finite = !double.IsNaN(meta.creationTimeUnix) && !double.IsInfinity(meta.creationTimeUnix)
                && float.IsFinite(meta.userHeight) && float.IsFinite(meta.bodyFrameRate);
            if (meta.restOffsets != null)
                for (int j = 0; j < meta.restOffsets.Length; j++) finite &= meta.restOffsets[j].IsFinite;
            if (!finite)
            {
                why = "non-finite numbers";
                return false;
            }
            why = null;
            return true;
        }

        /// <summary>What has been recovered so far; turned into the result once the file is read.</summary>
        sealed class ReadState
        {
            public readonly List<SessionDamage> damage = new List<SessionDamage>();
            public readonly List<SessionChunkInfo> chunks = new List<SessionChunkInfo>();
            public readonly List<DeviceSample> samples = new List<DeviceSample>();
            public readonly List<double> frameTimes = new List<double>();
            public readonly List<Vec3> roots = new List<Vec3>();
            public readonly List<Vec3> joints = new List<Vec3>();
            public readonly List<Quat> rotations = new List<Quat>();
            public SessionMetadata metadata;
            public int maxDevice = -1;
            public long recordedSamples, recordedFrames;
            public bool sawEnd;
            public uint endSamples, endFrames, endSequence;
            public long endOffset;
            public int skippedUnknown;

            // Per finding: the recovered samples and frames before it, to date the loss once everything is read.
            readonly List<Anchor> anchors = new List<Anchor>();

            struct Anchor { public int samplesBefore, framesBefore, samplesAfter, framesAfter; public bool timed; }

            /// <summary>A loss between what was recovered so far and what follows.</summary>
            public void Add(SessionDamageKind kind, long offset, long length, long sequence, string message,
                uint chunkType = 0, long lostSamples = -1, long lostFrames = -1) =>
                AddAround(kind, offset, length, sequence, message, chunkType, lostSamples, lostFrames, samples.Count, frameTimes.Count);

            /// <summary>A loss inside a chunk whose good records, recovered from the given counts on, were kept.</summary>
            public void AddAround(SessionDamageKind kind, long offset, long length, long sequence, string message,
                uint chunkType, long lostSamples, long lostFrames, int samplesBefore, int framesBefore)
            {
                damage.Add(new SessionDamage(kind, offset, length, sequence, message, chunkType, lostSamples, lostFrames, double.NaN, double.NaN));
                anchors.Add(new Anchor
                {
                    samplesBefore = samplesBefore, framesBefore = framesBefore,
                    samplesAfter = samples.Count, framesAfter = frameTimes.Count, timed = true,
                });
            }

            /// <summary>A finding that loses no timed data (a header, metadata, totals).</summary>
            public void AddUntimed(SessionDamageKind kind, long offset, long length, long sequence, string message,
                uint chunkType = 0, long lostSamples = 0, long lostFrames = 0)
            {
                damage.Add(new SessionDamage(kind, offset, length, sequence, message, chunkType, lostSamples, lostFrames, double.NaN, double.NaN));
                anchors.Add(default);
            }

            /// <summary>
            /// The time range of each loss: from the last recovered timestamp before it to the first after it, in
            /// the body frames for a BODY chunk, in the device samples otherwise; NaN at an end of the recording.
            /// </summary>
            void DateLosses()
            {
                for (int i = 0; i < damage.Count; i++)
                {
                    Anchor a = anchors[i];
                    if (!a.timed) continue;
                    SessionDamage d = damage[i];
                    double from = double.NaN, to = double.NaN;
                    bool body = d.ChunkType == SessionFormat.TypeBody || (samples.Count == 0 && frameTimes.Count > 0);
                    if (body)
                    {
                        if (a.framesBefore > 0) from = frameTimes[a.framesBefore - 1];
                        if (a.framesAfter < frameTimes.Count) to = frameTimes[a.framesAfter];
                    }
                    else
                    {
                        if (a.samplesBefore > 0) from = samples[a.samplesBefore - 1].pose.timestamp;
                        if (a.samplesAfter < samples.Count) to = samples[a.samplesAfter].pose.timestamp;
                    }
                    damage[i] = new SessionDamage(d.Kind, d.Offset, d.Length, d.Sequence, d.Message, d.ChunkType,
                        d.LostSamples, d.LostFrames, from, to);
                }
            }

            public SessionReadResult Finish(long fileLength, ushort minor, SessionReadStatistics statistics)
            {
                if (metadata == null)
                {
                    metadata = SessionMetadata.ForHeadAndControllers(0f);
                    for (int d = 3; d <= maxDevice; d++) metadata.devices.Add(new SessionDeviceInfo("device" + d, 0f));
                    AddUntimed(SessionDamageKind.MissingMetadata, SessionFormat.HeaderSize, 0, 0,
                        "no intact META chunk; defaults used (head, left, right; unknown rates, height and body shape)");
                }
                if (!sawEnd)
                    Add(SessionDamageKind.MissingEnd, fileLength, 0, -1, "no END chunk: the recording was not closed");
                else if (endSamples != recordedSamples || endFrames != recordedFrames)
                    AddUntimed(SessionDamageKind.CountMismatch, endOffset, 0, endSequence,
                        $"END counts {endSamples} samples and {endFrames} frames, {recordedSamples} and {recordedFrames} were found",
                        SessionFormat.TypeEnd, Math.Max(0, endSamples - recordedSamples), Math.Max(0, endFrames - recordedFrames));
                DateLosses();

                var session = new Session { metadata = metadata, samples = samples.ToArray() };
                session.SetGroundTruth(frameTimes, roots, joints, rotations);
                return new SessionReadResult(session, damage, chunks, minor, skippedUnknown, statistics);
            }
        }
    }
}
