using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The receiving side of one remote player (network-format.md, "Receiver"): takes the player's messages in any
    /// order, plays its devices back a little behind the sender and hands out three <see cref="DeviceReading"/>s per
    /// read, for a <see cref="DeviceGatherer"/> and a <see cref="BodyTracker"/> (or an <c>IDeviceSource</c>).
    /// <para>Timing: the sender's clock is mapped onto the local one by the lowest one-way delay among the last
    /// <see cref="RemotePlayerReceiverSettings.DelayWindow"/> frames; playback runs a delay behind it (fixed, or
    /// following the jitter), changing speed by at most <see cref="RemotePlayerReceiverSettings.delaySlewRate"/>
    /// and never going back. A read interpolates the two frames around the playback time (lerp, shortest-arc slerp);
    /// past the newest frame it extrapolates the last two frames' motion for up to
    /// <see cref="RemotePlayerReceiverSettings.maxExtrapolation"/>, then reports every device untracked (controllers
    /// masked; the head lost, so the tracker holds the pose) until frames come again.</para>
    /// <para>Refused, counted in <see cref="Counters"/>, never thrown: messages the format refuses
    /// (<see cref="PlayerMessageError"/>), frames already buffered (duplicates), frames dated at or before the
    /// playback time (late), frames dated more than <see cref="RemotePlayerReceiverSettings.maxClockJump"/> from the
    /// sender's estimated clock (unless <see cref="RemotePlayerReceiverSettings.ClockJumpConfirmFrames"/> consistent
    /// ones in a row confirm the jump: a restarted or resumed sender; the stream is then re-anchored). A full buffer
    /// pushes its oldest frame out.</para>
    /// All storage is allocated in the constructor: <see cref="Receive"/> and <see cref="Read"/> allocate nothing.
    /// Not thread-safe: one receiver per remote player.
    /// </summary>
    public sealed class RemotePlayerReceiver
    {
        const int Capacity = RemotePlayerReceiverSettings.Capacity;
        const int Window = RemotePlayerReceiverSettings.DelayWindow;

        readonly PlayerFrame[] _frames = new PlayerFrame[Capacity];
        readonly double[] _times = new double[Capacity];
        readonly double[] _delays = new double[Window];
        int _count, _delayCount, _delayNext;

        RemotePlayerReceiverSettings _settings;
        RemotePlayerCounters _counters;

        bool _started;
        uint _refCode;
        double _refTime;

        bool _lagSet, _played;
        double _lag, _lastLocal, _playback;

        int _jumpCount, _jumpSign;
        uint _jumpCode;

        BodyShape _body;
        bool _hasBody, _anyRevision;
        byte _bodyRevision;

        public RemotePlayerReceiver() : this(RemotePlayerReceiverSettings.Default) { }

        public RemotePlayerReceiver(in RemotePlayerReceiverSettings settings)
        {
            _settings = settings.Sanitized();
        }

        public ref readonly RemotePlayerReceiverSettings Settings => ref _settings;
        public RemotePlayerCounters Counters => _counters;
        /// <summary>Frames waiting in the buffer (the one being played included).</summary>
        public int BufferedFrames => _count;
        /// <summary>Whether a body message has arrived.</summary>
        public bool HasBody => _hasBody;
        /// <summary>The player's body (<see cref="BodyShape.Default"/> until a body message arrives).</summary>
        public BodyShape Body => _hasBody ? _body : BodyShape.Default;
        /// <summary>The last read's playback time on the sender's clock (s; NaN before the first read of a stream).</summary>
        public double PlaybackTime => _played ? _playback : double.NaN;
        /// <summary>How far playback runs behind local time (s): the clock offset plus the one-way delay plus the
        /// playback delay (NaN before the first read of a stream).</summary>
        public double PlaybackLag => _lagSet ? _lag : double.NaN;
        /// <summary>The playback delay now: the lag beyond the lowest one-way delay seen (NaN before the first read).</summary>
        public double PlaybackDelay => _lagSet && _delayCount > 0 ? _lag - MinDelay() : double.NaN;

        /// <summary>A new stream: frames, clock mapping, body and counters are forgotten.</summary>
        public void Reset()
        {
            ClearStream();
            _started = false;
            _counters = default;
            _hasBody = false;
            _anyRevision = false;
            _bodyRevision = 0;
        }

        /// <summary>
        /// Takes one message that arrived at <paramref name="localTime"/> (s, the clock reads are timed on); returns
        /// whether it was used (see the class remarks for what is refused).
        /// </summary>
        public bool Receive(ReadOnlySpan<byte> message, double localTime)
        {
            _counters.received++;
            PlayerMessageError e = PlayerMessage.Check(message, out PlayerMessageKind kind);
            if (e == PlayerMessageError.None && kind == PlayerMessageKind.Body) return ReceiveBody(message);
            PlayerFrame frame = default;
            if (e == PlayerMessageError.None) e = PlayerMessage.TryReadFrame(message, out frame);
            if (e != PlayerMessageError.None)
            {
                Count(e);
                return false;
            }
            if (double.IsNaN(localTime) || double.IsInfinity(localTime))
            {
                _counters.timeOutOfRange++;
                return false;
            }
            if (!_started)
            {
                Start(frame, localTime);
                return true;
            }
            double t = _refTime + PlayerMessage.TimeDifference(frame.time, _refCode) * PlayerMessage.TimeStep;
            double ahead = t - (localTime - MinDelay());
            if (!(Math.Abs(ahead) <= _settings.maxClockJump))
            {
                if (ConfirmJump(frame.time, ahead > 0 ? 1 : -1))
                {
                    _counters.resyncs++;
                    Start(frame, localTime);
                    return true;
                }
                _counters.timeOutOfRange++;
                return false;
            }
            _jumpCount = 0;
            bool buffered = IsBuffered(frame);
            if (_played && t <= _playback)
            {
                if (buffered) _counters.duplicates++;
                else _counters.late++;
                return false;
            }
            if (buffered)
            {
                _counters.duplicates++;
                return false;
            }
            if (!Insert(frame, t)) return false;
            AddDelay(localTime - t);
            if (t > _refTime)
            {
                _refTime = t;
                _refCode = frame.time;
            }
            _counters.acceptedFrames++;
            return true;
        }

        /// <summary>
        /// The remote player's devices at <paramref name="localTime"/> (Device order; at most three entries written),
        /// stamped with <paramref name="localTime"/>. Before the stream starts (or before its first frame is due)
        /// they read as disconnected. Allocation-free, never throws.
        /// </summary>
        public void Read(double localTime, Span<DeviceReading> readings)
        {
            int n = Math.Min(readings.Length, DevicePose.DeviceCount);
            if (!_started || _count == 0 || double.IsNaN(localTime) || double.IsInfinity(localTime))
            {
                for (int d = 0; d < n; d++) readings[d] = DeviceReading.Disconnected(localTime);
                return;
            }
            double target = TargetLag();
            if (!_lagSet)
            {
                _lag = MinDelay() + _settings.playbackDelay;
                _lagSet = true;
            }
            else if (localTime > _lastLocal)
            {
                double step = _settings.delaySlewRate * (localTime - _lastLocal);
                _lag += Math.Max(-step, Math.Min(step, target - _lag));
            }
            if (!_played || localTime > _lastLocal) _lastLocal = localTime;
            double p = localTime - _lag;
            if (_played && !(p >= _playback)) p = _playback;
            _playback = p;
            _played = true;
            Prune(p);
            Sample(p, localTime, readings.Slice(0, n));
        }

        bool ReceiveBody(ReadOnlySpan<byte> message)
        {
            PlayerMessageError e = PlayerMessage.TryReadBody(message, out BodyShape shape, out byte revision);
            if (e != PlayerMessageError.None)
            {
                Count(e);
                return false;
            }
            _counters.acceptedBodies++;
            int newer = (byte)(revision - _bodyRevision);
            if (!_hasBody || _anyRevision || (newer > 0 && newer < 128))
            {
                _body = shape;
                _hasBody = true;
                _anyRevision = false;
                _bodyRevision = revision;
                _counters.bodyChanges++;
            }
            return true;
        }

        void Count(PlayerMessageError e)
        {
            switch (e)
            {
                case PlayerMessageError.Truncated: _counters.truncated++; break;
                case PlayerMessageError.Oversized: _counters.oversized++; break;
                case PlayerMessageError.WrongVersion: _counters.wrongVersion++; break;
                case PlayerMessageError.UnknownKind: _counters.unknownKind++; break;
                case PlayerMessageError.BadChecksum: _counters.badChecksum++; break;
                default: _counters.invalidValue++; break;
            }
        }

        void ClearStream()
        {
            _count = 0;
            _delayCount = 0;
            _delayNext = 0;
            _lagSet = false;
            _played = false;
            _jumpCount = 0;
        }

        /// <summary>The first frame of a stream (or of a re-anchored one) fixes the sender's time origin.</summary>
        void Start(in PlayerFrame frame, double localTime)
        {
            ClearStream();
            _started = true;
            // A restarted sender numbers its body revisions afresh.
            _anyRevision = _hasBody;
            _refCode = frame.time;
            _refTime = frame.time * PlayerMessage.TimeStep;
            Insert(frame, _refTime);
            AddDelay(localTime - _refTime);
            _counters.acceptedFrames++;
        }

        bool ConfirmJump(uint code, int sign)
        {
            bool follows = false;
            if (_jumpCount > 0 && sign == _jumpSign)
            {
                double step = PlayerMessage.TimeDifference(code, _jumpCode) * PlayerMessage.TimeStep;
                follows = step > 0 && step <= _settings.maxClockJump;
            }
            _jumpCount = follows ? _jumpCount + 1 : 1;
            _jumpSign = sign;
            _jumpCode = code;
            if (_jumpCount < RemotePlayerReceiverSettings.ClockJumpConfirmFrames) return false;
            _jumpCount = 0;
            return true;
        }

        bool IsBuffered(in PlayerFrame frame)
        {
            for (int i = 0; i < _count; i++)
                if (_frames[i].time == frame.time || _frames[i].sequence == frame.sequence) return true;
            return false;
        }

        bool Insert(in PlayerFrame frame, double t)
        {
            if (_count == Capacity)
            {
                _counters.overflow++;
                if (t < _times[0]) return false;
                Array.Copy(_frames, 1, _frames, 0, Capacity - 1);
                Array.Copy(_times, 1, _times, 0, Capacity - 1);
                _count--;
            }
            int at = _count;
            while (at > 0 && _times[at - 1] > t)
            {
                _frames[at] = _frames[at - 1];
                _times[at] = _times[at - 1];
                at--;
            }
            _frames[at] = frame;
            _times[at] = t;
            _count++;
            return true;
        }

        void AddDelay(double delay)
        {
            _delays[_delayNext] = delay;
            _delayNext = (_delayNext + 1) % Window;
            if (_delayCount < Window) _delayCount++;
        }

        double MinDelay()
        {
            if (_delayCount == 0) return 0;
            double m = double.PositiveInfinity;
            for (int i = 0; i < _delayCount; i++) m = Math.Min(m, _delays[i]);
            return m;
        }

        double TargetLag()
        {
            double min = double.PositiveInfinity, max = double.NegativeInfinity;
            for (int i = 0; i < _delayCount; i++)
            {
                min = Math.Min(min, _delays[i]);
                max = Math.Max(max, _delays[i]);
            }
            if (_delayCount == 0) min = max = 0;
            if (!_settings.adaptiveDelay) return min + _settings.playbackDelay;
            double delay = Math.Max(_settings.minDelay, Math.Min(_settings.maxDelay, max - min + _settings.delayMargin));
            return min + delay;
        }

        /// <summary>Keeps the frames after the playback time and the two newest at or before it (the one played and
        /// its predecessor, for the extrapolation's velocity).</summary>
        void Prune(double p)
        {
            int drop = 0;
            while (_count - drop >= 3 && _times[drop + 2] <= p) drop++;
            if (drop == 0) return;
            Array.Copy(_frames, drop, _frames, 0, _count - drop);
            Array.Copy(_times, drop, _times, 0, _count - drop);
            _count -= drop;
        }

        void Sample(double p, double stamp, Span<DeviceReading> readings)
        {
            int i = -1;
            while (i + 1 < _count && _times[i + 1] <= p) i++;
            if (i < 0)
            {
                for (int d = 0; d < readings.Length; d++) readings[d] = DeviceReading.Disconnected(stamp);
                return;
            }
            if (i + 1 < _count && _times[i + 1] - _times[i] <= _settings.maxInterpolationGap)
            {
                float u = (float)((p - _times[i]) / (_times[i + 1] - _times[i]));
                for (int d = 0; d < readings.Length; d++)
                    readings[d] = Interpolate(_frames[i][d], _frames[i + 1][d], u, stamp);
                if (p > _times[i]) _counters.interpolatedReads++;
                return;
            }
            int prev = i > 0 && _times[i] - _times[i - 1] <= _settings.maxInterpolationGap ? i - 1 : -1;
            double gap = p - _times[i];
            bool lost = gap > _settings.maxExtrapolation;
            if (lost) _counters.gapReads++;
            else if (gap > 0) _counters.extrapolatedReads++;
            double ahead = Math.Min(gap, _settings.maxExtrapolation);
            for (int d = 0; d < readings.Length; d++)
            {
                DeviceReading r = _frames[i][d];
                if (prev >= 0 && ahead > 0) r = Extrapolate(_frames[prev][d], r, _times[i] - _times[prev], ahead);
                if (lost) r.isTracked = false;
                r.timestamp = stamp;
                readings[d] = r;
            }
        }

        static bool PositionValid(in DeviceReading r) =>
            r.connected && r.isTracked && (r.trackingState & DeviceTrackingFlags.Position) != 0;

        static bool RotationValid(in DeviceReading r) =>
            r.connected && (r.trackingState & DeviceTrackingFlags.Rotation) != 0;

        static DeviceReading Interpolate(in DeviceReading a, in DeviceReading b, float u, double stamp)
        {
            DeviceReading r = a;
            if (PositionValid(a) && PositionValid(b)) r.position = Vec3.Lerp(a.position, b.position, u);
            if (RotationValid(a) && RotationValid(b)) r.rotation = Quat.Slerp(a.rotation, b.rotation, u);
            r.timestamp = stamp;
            return r;
        }

        /// <summary>The last frame's reading carried <paramref name="ahead"/> seconds on at the motion between the
        /// two newest frames; the speed is capped and the turn limited to a radian.</summary>
        static DeviceReading Extrapolate(in DeviceReading before, in DeviceReading last, double span, double ahead)
        {
            DeviceReading r = last;
            if (!(span > 0)) return r;
            if (PositionValid(before) && PositionValid(last))
            {
                Vec3 v = (last.position - before.position) / (float)span;
                float speed = v.Length;
                if (speed > RemotePlayerReceiverSettings.MaxExtrapolationSpeed)
                    v = v * (RemotePlayerReceiverSettings.MaxExtrapolationSpeed / speed);
                r.position = last.position + v * (float)ahead;
            }
            if (RotationValid(before) && RotationValid(last))
            {
                float factor = (float)(ahead / span);
                float angle = Quat.Angle(before.rotation, last.rotation);
                if (angle * factor > 1f) factor = 1f / angle;
                r.rotation = Quat.Slerp(before.rotation, last.rotation, 1f + factor);
            }
            return r;
        }
    }
}
