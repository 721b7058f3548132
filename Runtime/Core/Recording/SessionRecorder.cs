using System;
using System.Collections.Generic;
using System.IO;

namespace EgoMDM.Core
{
    /// <summary>
    /// Records a play-mode session: each frame's device readings (or samples) and optionally the body's poses as
    /// ground truth (what the body did), through a <see cref="SessionWriter"/> whose chunks reach the OS as they
    /// fill. Pending samples and frames are also written every <see cref="SessionRecorderSettings.flushInterval"/>
    /// of session time, so a crash loses at most the last chunk or interval; the rest is read back by
    /// <see cref="SessionReader"/> (a cut file reads as <c>MissingEnd</c> plus what was cut).
    /// <para>A recording never replaces a file: <see cref="CreateFile"/> takes <c>name.egosession</c>, or the first
    /// free <c>name (1).egosession</c>, <c>name (2).egosession</c>, ... (created with <c>FileMode.CreateNew</c>, so not
    /// even a file appearing meanwhile is overwritten). A write that fails mid-recording (disk full, drive removed)
    /// stops the recording (<see cref="IsFaulted"/>, <see cref="Error"/>) without an exception per frame; what was
    /// written stays readable.</para>
    /// </summary>
    public sealed class SessionRecorder : IDisposable
    {
        /// <summary>How many "name (n)" alternatives are tried before giving up.</summary>
        public const int MaxNameAttempts = 10000;

        readonly Stream _stream;
        readonly SessionWriter _writer;
        readonly SessionRecorderSettings _settings;
        readonly TrackingLossDetector _loss = new TrackingLossDetector();
        DeviceGatherer _gatherer = DeviceGatherer.Create();
        double _first = double.NaN, _last = double.NaN, _lastFlush = double.NaN;
        bool _finished;

        /// <summary>Records into a stream (the caller's file, or memory for tests). The stream is disposed with the recorder unless <paramref name="leaveOpen"/>.</summary>
        public SessionRecorder(Stream stream, SessionMetadata metadata, SessionRecorderSettings settings, bool leaveOpen = false)
        {
            if (stream == null) throw new ArgumentNullException(nameof(stream));
            _settings = Check(settings);
            _stream = stream;
            _writer = new SessionWriter(stream, metadata, _settings.samplesPerChunk, _settings.framesPerChunk, leaveOpen);
        }

        SessionRecorder(Stream stream, SessionMetadata metadata, SessionRecorderSettings settings, string path)
            : this(stream, metadata, settings)
        {
            Path = path;
        }

        /// <summary>
        /// Starts a recording in a new file of <paramref name="folder"/> (created if missing) named after
        /// <paramref name="name"/> (<see cref="AvailablePath"/>). Refuses with <see cref="SessionRecordingException"/>
        /// a folder that cannot be created or written and a name that is not a plain file name; nothing existing
        /// is touched.
        /// </summary>
        public static SessionRecorder CreateFile(string folder, string name, SessionMetadata metadata, SessionRecorderSettings settings)
        {
            if (metadata == null) throw new ArgumentNullException(nameof(metadata));
            settings = Check(settings);
            string baseName = CheckName(name);
            if (string.IsNullOrEmpty(folder)) throw new SessionRecordingException("no recording folder given");
            try { Directory.CreateDirectory(folder); }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is NotSupportedException || e is ArgumentException)
            {
                throw new SessionRecordingException($"cannot record in '{folder}': the folder cannot be created ({e.Message}). Choose another recording folder.", e);
            }
            for (int i = 0; i < MaxNameAttempts; i++)
            {
                string path = System.IO.Path.Combine(folder, CandidateName(baseName, i));
                if (File.Exists(path) || Directory.Exists(path)) continue;
                FileStream fs;
                try { fs = new FileStream(path, FileMode.CreateNew, FileAccess.Write, FileShare.Read); }
                catch (IOException) when (File.Exists(path)) { continue; } // appeared meanwhile: never overwrite
                catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is NotSupportedException)
                {
                    throw new SessionRecordingException($"cannot record in '{folder}': a file cannot be created there ({e.Message}). Choose another recording folder.", e);
                }
                try
                {
                    return new SessionRecorder(fs, metadata, settings, path);
                }
                catch (Exception e)
                {
                    fs.Dispose();
                    try { File.Delete(path); } catch (IOException) { } catch (UnauthorizedAccessException) { }
                    if (e is IOException || e is UnauthorizedAccessException)
                        throw new SessionRecordingException($"cannot record in '{folder}': writing the session's header failed ({e.Message}).", e);
                    throw;
                }
            }
            throw new SessionRecordingException($"cannot record in '{folder}': '{baseName}{SessionFormat.FileExtension}' and its {MaxNameAttempts - 1} numbered alternatives all exist. Choose another name or folder.");
        }

        /// <summary>The path a new recording named <paramref name="name"/> would take in the folder now: the name, or the first free "name (n)".</summary>
        public static string AvailablePath(string folder, string name)
        {
            string baseName = CheckName(name);
            for (int i = 0; i < MaxNameAttempts; i++)
            {
                string path = System.IO.Path.Combine(folder, CandidateName(baseName, i));
                if (!File.Exists(path) && !Directory.Exists(path)) return path;
            }
            return null;
        }

        static string CandidateName(string baseName, int i) =>
            i == 0 ? baseName + SessionFormat.FileExtension : $"{baseName} ({i}){SessionFormat.FileExtension}";

        static string CheckName(string name)
        {
            if (string.IsNullOrWhiteSpace(name)) throw new SessionRecordingException("a recording needs a name");
            if (name.EndsWith(SessionFormat.FileExtension, StringComparison.OrdinalIgnoreCase))
                name = name.Substring(0, name.Length - SessionFormat.FileExtension.Length);
            if (name.IndexOfAny(System.IO.Path.GetInvalidFileNameChars()) >= 0 || name.IndexOf('/') >= 0 || name.IndexOf('\\') >= 0 || name == "." || name == "..")
                throw new SessionRecordingException($"'{name}' is not a plain file name (no folders, no characters a file name cannot hold)");
            return name;
        }

        static SessionRecorderSettings Check(SessionRecorderSettings s)
        {
            if (s.samplesPerChunk == 0 && s.framesPerChunk == 0 && s.flushInterval == 0 && !s.syncToDisk) return SessionRecorderSettings.Default;
            if (s.samplesPerChunk < 1) throw new ArgumentOutOfRangeException(nameof(s.samplesPerChunk), s.samplesPerChunk, "at least one sample per chunk");
            if (s.framesPerChunk < 1) throw new ArgumentOutOfRangeException(nameof(s.framesPerChunk), s.framesPerChunk, "at least one frame per chunk");
            if (double.IsNaN(s.flushInterval)) s.flushInterval = 0;
            return s;
        }

        /// <summary>The file being written (null when recording into a caller's stream).</summary>
        public string Path { get; }
        public bool IsRecording => !_finished && !IsFaulted;
        /// <summary>A write failed: the recording stopped there (<see cref="Error"/> says why); what was written is kept.</summary>
        public bool IsFaulted => Error != null;
        public string Error { get; private set; }

        /// <summary>Session time recorded (s): from the first to the last sample or frame time.</summary>
        public double ElapsedSeconds => double.IsNaN(_first) ? 0.0 : _last - _first;
        /// <summary>Bytes handed to the stream so far (complete chunks: what a crash keeps).</summary>
        public long BytesWritten
        {
            get
            {
                try { return _stream.CanSeek ? _stream.Position : -1; }
                catch (ObjectDisposedException) { return _finishedBytes; }
            }
        }
        long _finishedBytes;
        public long SampleCount => _writer.TotalSamples;
        public long FrameCount => _writer.TotalFrames;
        /// <summary>Where a device reported itself untracked (open at the end while still lost).</summary>
        public List<TrackingLossMarker> TrackingLossMarkers => _loss.Markers();
        public bool IsLost(Device device) => _loss.IsLost(device);

        /// <summary>
        /// One frame's device readings (head, left, right) turned into samples by the gathering rules the live body
        /// uses (<see cref="DeviceGatherer"/>: repeated or stale readings add nothing), recorded as read: the
        /// controllers are not mapped grip to wrist, so a session of live grip poses is recorded through
        /// <see cref="LiveRecording"/> (what the body was fed). Returns how many samples it recorded.
        /// </summary>
        public int RecordReadings(ReadOnlySpan<DeviceReading> readings)
        {
            if (!IsRecording) return 0;
            Span<DevicePose> samples = stackalloc DevicePose[DevicePose.DeviceCount];
            Span<bool> fresh = stackalloc bool[DevicePose.DeviceCount];
            _gatherer.Gather(readings, samples, fresh);
            int n = 0;
            for (int d = 0; d < DevicePose.DeviceCount; d++)
                if (fresh[d] && RecordSample((Device)d, samples[d])) n++;
            return n;
        }

        /// <summary>One device sample; false when not recording or the sample's time is not finite.</summary>
        public bool RecordSample(Device device, in DevicePose pose)
        {
            if (!IsRecording || !IsFiniteTime(pose.timestamp)) return false;
            try
            {
                if (!_writer.AppendSample((int)device, pose)) return false;
                _loss.Add(device, pose.isTracked, pose.timestamp);
                Tick(pose.timestamp);
                return true;
            }
            catch (Exception e) when (IsWriteFailure(e)) { Fault(e); return false; }
        }

        /// <summary>The body's pose at a time, as ground truth (root, 22 positions, 22 local rotations).</summary>
        public bool RecordBodyPose(double time, in BodyPose pose)
        {
            if (!IsRecording || !IsFiniteTime(time)) return false;
            Span<Vec3> positions = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> local = stackalloc Quat[Skeleton.JointCount];
            pose.CopyPositions(positions);
            pose.CopyLocalRotations(local);
            try
            {
                if (!_writer.AppendFrame(time, pose.rootPosition, positions, local)) return false;
                Tick(time);
                return true;
            }
            catch (Exception e) when (IsWriteFailure(e)) { Fault(e); return false; }
        }

        /// <summary>Writes what is pending as chunks now (with <paramref name="toDisk"/> forced to the storage device).</summary>
        public void Flush(bool toDisk)
        {
            if (!IsRecording) return;
            try
            {
                _writer.Flush(toDisk);
                _lastFlush = _last;
            }
            catch (Exception e) when (IsWriteFailure(e)) { Fault(e); }
        }

        /// <summary>Writes the pending chunks and the END chunk and closes the file; idempotent. A faulted recording is only closed.</summary>
        public void Finish()
        {
            if (_finished) return;
            _finished = true;
            try
            {
                if (!IsFaulted) _writer.Finish();
                _finishedBytes = BytesWritten;
            }
            catch (Exception e) when (IsWriteFailure(e)) { Error = Error ?? Describe(e); }
            try { _writer.Dispose(); }
            catch (Exception e) when (IsWriteFailure(e)) { Error = Error ?? Describe(e); }
        }

        public void Dispose() => Finish();

        void Tick(double time)
        {
            if (double.IsNaN(_first)) { _first = time; _lastFlush = time; }
            if (double.IsNaN(_last) || time > _last) _last = time;
            if (_settings.flushInterval > 0 && _last - _lastFlush >= _settings.flushInterval)
            {
                _writer.Flush(_settings.syncToDisk);
                _lastFlush = _last;
            }
        }

        void Fault(Exception e)
        {
            Error = Describe(e);
            try { _finishedBytes = BytesWritten; } catch (Exception) { }
        }

        string Describe(Exception e) =>
            $"recording stopped: writing {(Path ?? "the session")} failed ({e.Message}); the {SampleCount} samples and {FrameCount} frames written before are kept";

        static bool IsWriteFailure(Exception e) => e is IOException || e is UnauthorizedAccessException || e is ObjectDisposedException || e is NotSupportedException;

        static bool IsFiniteTime(double t) => !double.IsNaN(t) && !double.IsInfinity(t);
    }
}
