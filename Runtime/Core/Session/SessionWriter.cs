using System;
using System.Collections.Generic;
using System.IO;
using System.Text;

namespace EgoMDM.Core
{
    /// <summary>
    /// Records a session as it happens (session-format.md, "Writing"): samples and frames are packed straight into
    /// preallocated chunk buffers, so appending allocates nothing; a full buffer becomes one checksummed chunk on
    /// the stream, which bounds what a crash can lose to the chunks still in memory.
    /// </summary>
    public sealed class SessionWriter : IDisposable
    {
        readonly Stream _stream;
        readonly bool _leaveOpen;
        readonly int _deviceCount;
        readonly int _samplesPerChunk, _framesPerChunk;
        // Each buffer holds a whole chunk: header, record table, records, room for the CRC.
        readonly byte[] _samples, _frames;
        int _pendingSamples, _pendingFrames;
        uint _sequence;
        long _totalSamples, _totalFrames;
        bool _finished;

        public long TotalSamples => _totalSamples;
        public long TotalFrames => _totalFrames;
        /// <summary>Samples refused because their device id was outside the metadata's device list.</summary>
        public long RejectedSamples { get; private set; }

        public SessionWriter(Stream stream, SessionMetadata metadata,
            int samplesPerChunk = SessionFormat.DefaultSamplesPerChunk,
            int framesPerChunk = SessionFormat.DefaultFramesPerChunk, bool leaveOpen = false)
        {
            if (stream == null) throw new ArgumentNullException(nameof(stream));
            if (metadata == null) throw new ArgumentNullException(nameof(metadata));
            if (samplesPerChunk < 1 || (long)samplesPerChunk * SessionFormat.SampleRecordSize > SessionFormat.MaxPayloadLength - 8)
                throw new ArgumentOutOfRangeException(nameof(samplesPerChunk));
            if (framesPerChunk < 1 || (long)framesPerChunk * SessionFormat.BodyRecordSize > SessionFormat.MaxPayloadLength - 8)
                throw new ArgumentOutOfRangeException(nameof(framesPerChunk));
            _stream = stream;
            _leaveOpen = leaveOpen;
            _samplesPerChunk = samplesPerChunk;
            _framesPerChunk = framesPerChunk;
            _samples = new byte[RecordChunkSize(samplesPerChunk, SessionFormat.SampleRecordSize)];
            _frames = new byte[RecordChunkSize(framesPerChunk, SessionFormat.BodyRecordSize)];
            byte[] meta = EncodeMetadata(metadata);
            _deviceCount = metadata.devices.Count;
            WriteHeader();
            WriteChunk(SessionFormat.TypeMeta, meta, meta.Length);
        }

        static int RecordChunkSize(int records, int recordSize) =>
            SessionFormat.ChunkOverhead + SessionFormat.RecordTableHeaderSize + records * recordSize;

        /// <summary>Appends one device report; false (and nothing written) for an unknown device or after <see cref="Finish"/>.</summary>
        public bool AppendSample(int device, in DevicePose pose)
        {
            if (_finished || (uint)device >= (uint)_deviceCount)
            {
                if (!_finished) RejectedSamples++;
                return false;
            }
            Span<byte> d = _samples;
            int at = SessionFormat.ChunkHeaderSize + SessionFormat.RecordTableHeaderSize + _pendingSamples * SessionFormat.SampleRecordSize;
            d[at] = (byte)device;
            d[at + 1] = pose.isTracked ? (byte)1 : (byte)0;
            LittleEndian.WriteF64(d, at + 2, pose.timestamp);
            LittleEndian.WriteVec3(d, at + 10, pose.position);
            LittleEndian.WriteQuat(d, at + 22, pose.rotation);
            _totalSamples++;
            if (++_pendingSamples == _samplesPerChunk) EmitSamples();
            return true;
        }

        /// <summary>
        /// Appends one ground-truth frame; false after <see cref="Finish"/> or when the spans are not 22 long.
        /// </summary>
        public bool AppendFrame(double timestamp, Vec3 root, ReadOnlySpan<Vec3> jointPositions, ReadOnlySpan<Quat> localRotations)
        {
            if (_finished || jointPositions.Length != SessionFormat.JointCount || localRotations.Length != SessionFormat.JointCount)
                return false;
            Span<byte> d = _frames;
            int at = SessionFormat.ChunkHeaderSize + SessionFormat.RecordTableHeaderSize + _pendingFrames * SessionFormat.BodyRecordSize;
            LittleEndian.WriteF64(d, at, timestamp);
            LittleEndian.WriteVec3(d, at + 8, root);
            at += 20;
            for (int j = 0; j < SessionFormat.JointCount; j++, at += 12) LittleEndian.WriteVec3(d, at, jointPositions[j]);
            for (int j = 0; j < SessionFormat.JointCount; j++, at += 16) LittleEndian.WriteQuat(d, at, localRotations[j]);
            _totalFrames++;
            if (++_pendingFrames == _framesPerChunk) EmitFrames();
            return true;
        }

        /// <summary>Writes the pending samples, then the pending frames, as chunks (each handed to the OS at once).</summary>
        public void Flush() => Flush(false);

        /// <summary>
        /// As <see cref="Flush()"/>; with <paramref name="toDisk"/> the chunks are also forced to the storage device
        /// (<c>FileStream.Flush(true)</c>), so they survive a power cut or an OS crash, not only the app's death.
        /// That costs a device round trip (milliseconds): a recorder calls it now and then (say once a second), not
        /// every frame.
        /// </summary>
        public void Flush(bool toDisk)
        {
            if (_finished) return;
            EmitSamples();
            EmitFrames();
            FlushStream(toDisk);
        }

        void FlushStream(bool toDisk)
        {
            if (toDisk && _stream is FileStream file) file.Flush(true);
            else _stream.Flush();
        }

        /// <summary>Flushes and writes the END chunk; later appends are refused. Idempotent.</summary>
        public void Finish()
        {
            if (_finished) return;
            EmitSamples();
            EmitFrames();
            var end = new byte[8];
            LittleEndian.WriteU32(end, 0, (uint)_totalSamples);
            LittleEndian.WriteU32(end, 4, (uint)_totalFrames);
            WriteChunk(SessionFormat.TypeEnd, end, end.Length);
            FlushStream(true);
            _finished = true;
        }

        public void Dispose()
        {
            Finish();
            if (!_leaveOpen) _stream.Dispose();
        }

        void EmitSamples()
        {
            if (_pendingSamples == 0) return;
            EmitRecords(_samples, SessionFormat.TypeDevices, _pendingSamples, SessionFormat.SampleRecordSize);
            _pendingSamples = 0;
        }

        void EmitFrames()
        {
            if (_pendingFrames == 0) return;
            EmitRecords(_frames, SessionFormat.TypeBody, _pendingFrames, SessionFormat.BodyRecordSize);
            _pendingFrames = 0;
        }

        void EmitRecords(byte[] buffer, uint type, int count, int recordSize)
        {
            int payload = SessionFormat.RecordTableHeaderSize + count * recordSize;
            LittleEndian.WriteU32(buffer, SessionFormat.ChunkHeaderSize, (uint)count);
            LittleEndian.WriteU16(buffer, SessionFormat.ChunkHeaderSize + 4, (ushort)recordSize);
            SealAndWrite(buffer, type, payload);
        }

        void WriteHeader()
        {
            var h = new byte[SessionFormat.HeaderSize];
            SessionFormat.Magic.CopyTo(h, 0);
            LittleEndian.WriteU16(h, 8, SessionFormat.MajorVersion);
            LittleEndian.WriteU16(h, 10, SessionFormat.MinorVersion);
            LittleEndian.WriteU32(h, 12, Crc32.Compute(new ReadOnlySpan<byte>(h, 0, 12)));
            _stream.Write(h, 0, h.Length);
        }

        void WriteChunk(uint type, byte[] payload, int length)
        {
            var buffer = new byte[SessionFormat.ChunkOverhead + length];
            Buffer.BlockCopy(payload, 0, buffer, SessionFormat.ChunkHeaderSize, length);
            SealAndWrite(buffer, type, length);
        }

        /// <summary>Fills in the chunk header and CRC around a payload already at offset 16, then writes it in one call.</summary>
        void SealAndWrite(byte[] buffer, uint type, int payloadLength)
        {
            LittleEndian.WriteU32(buffer, 0, SessionFormat.ChunkSync);
            LittleEndian.WriteU32(buffer, 4, type);
            LittleEndian.WriteU32(buffer, 8, _sequence++);
            LittleEndian.WriteU32(buffer, 12, (uint)payloadLength);
            int crcAt = SessionFormat.ChunkHeaderSize + payloadLength;
            LittleEndian.WriteU32(buffer, crcAt, Crc32.Compute(new ReadOnlySpan<byte>(buffer, 4, crcAt - 4)));
            _stream.Write(buffer, 0, crcAt + 4);
            // Out of the stream's buffer to the OS: a killed app then loses only chunks not yet written, as the
            // format promises, not the last few kilobytes of complete chunks.
            _stream.Flush();
        }

        static byte[] EncodeMetadata(SessionMetadata m)
        {
            int deviceCount = m.devices.Count;
            if (deviceCount < 1 || deviceCount > SessionFormat.MaxDevices)
                throw new ArgumentException($"a session has 1..{SessionFormat.MaxDevices} devices, not {deviceCount}");
            if (m.restOffsets != null && m.restOffsets.Length != SessionFormat.JointCount)
                throw new ArgumentException($"restOffsets must hold {SessionFormat.JointCount} offsets");
            if (m.tags.Count > ushort.MaxValue) throw new ArgumentException("too many tags");
            var ms = new MemoryStream();
            var scratch = new byte[8];
            void F32(float v) { LittleEndian.WriteF32(scratch, 0, v); ms.Write(scratch, 0, 4); }
            void U8(byte v) => ms.WriteByte(v);
            void Str(string s)
            {
                byte[] b = Encoding.UTF8.GetBytes(s ?? "");
                if (b.Length > ushort.MaxValue) throw new ArgumentException("a metadata string is longer than 65535 UTF-8 bytes");
                LittleEndian.WriteU16(scratch, 0, (ushort)b.Length);
                ms.Write(scratch, 0, 2);
                ms.Write(b, 0, b.Length);
            }
            LittleEndian.WriteF64(scratch, 0, m.creationTimeUnix);
            ms.Write(scratch, 0, 8);
            F32(m.userHeight);
            F32(m.bodyFrameRate);
            U8((byte)deviceCount);
            for (int i = 0; i < deviceCount; i++)
            {
                Str(m.devices[i].name);
                F32(m.devices[i].nominalRate);
            }
            U8(m.restOffsets != null ? (byte)1 : (byte)0);
            if (m.restOffsets != null)
                for (int j = 0; j < SessionFormat.JointCount; j++)
                {
                    F32(m.restOffsets[j].x);
                    F32(m.restOffsets[j].y);
                    F32(m.restOffsets[j].z);
                }
            Str(m.modelHash);
            LittleEndian.WriteU16(scratch, 0, (ushort)m.tags.Count);
            ms.Write(scratch, 0, 2);
            foreach (KeyValuePair<string, string> tag in m.tags)
            {
                Str(tag.Key);
                Str(tag.Value);
            }
            return ms.ToArray();
        }

        /// <summary>
        /// The canonical layout of a whole session (all samples, then all frames): byte-identical to the Python
        /// writer for the same content and chunk sizes.
        /// </summary>
        public static void Write(Stream stream, Session session,
            int samplesPerChunk = SessionFormat.DefaultSamplesPerChunk, int framesPerChunk = SessionFormat.DefaultFramesPerChunk)
        {
            using (var w = new SessionWriter(stream, session.metadata, samplesPerChunk, framesPerChunk, leaveOpen: true))
            {
                for (int i = 0; i < session.samples.Length; i++) w.AppendSample(session.samples[i].device, session.samples[i].pose);
                w.EmitSamples();
                for (int f = 0; f < session.FrameCount; f++)
                    w.AppendFrame(session.frameTimes[f], session.rootPositions[f], session.JointPositionsOf(f), session.LocalRotationsOf(f));
                w.Finish();
            }
        }

        public static byte[] ToBytes(Session session,
            int samplesPerChunk = SessionFormat.DefaultSamplesPerChunk, int framesPerChunk = SessionFormat.DefaultFramesPerChunk)
        {
            var ms = new MemoryStream();
            Write(ms, session, samplesPerChunk, framesPerChunk);
            return ms.ToArray();
        }

        /// <summary>
        /// A whole session to a file, replacing it whole or not at all (<see cref="AtomicFile"/>): a process killed
        /// while writing leaves the previous file as it was.
        /// </summary>
        public static void WriteFile(string path, Session session,
            int samplesPerChunk = SessionFormat.DefaultSamplesPerChunk, int framesPerChunk = SessionFormat.DefaultFramesPerChunk)
        {
            using (AtomicFile file = AtomicFile.Create(path))
            {
                Write(file.Stream, session, samplesPerChunk, framesPerChunk);
                file.Commit();
            }
        }

        /// <summary>
        /// Starts a live recording in a new file (a recorder's writer): chunks reach the OS as they are written, so
        /// a crash keeps every complete chunk. Refuses (IOException) a path that exists: a new recording never
        /// replaces an old one.
        /// </summary>
        public static SessionWriter CreateFile(string path, SessionMetadata metadata,
            int samplesPerChunk = SessionFormat.DefaultSamplesPerChunk, int framesPerChunk = SessionFormat.DefaultFramesPerChunk)
        {
            var fs = new FileStream(path, FileMode.CreateNew, FileAccess.Write, FileShare.Read);
            try
            {
                return new SessionWriter(fs, metadata, samplesPerChunk, framesPerChunk);
            }
            catch
            {
                fs.Dispose();
                File.Delete(path);
                throw;
            }
        }
    }
}
