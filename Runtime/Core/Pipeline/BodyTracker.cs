using System;
using System.Diagnostics;

namespace EgoMDM.Core
{
    /// <summary>
    /// The per-frame full-body pipeline of one avatar: device samples in (any rate, any arrival order across
    /// devices), a <see cref="BodyPose"/> out at every 60 Hz tick (signals -> recurrent step -> K DDIM steps ->
    /// foot plant -> decode -> analytical limb IK), interpolated between ticks for the display rate by
    /// <see cref="Sample"/>.
    /// Everything is allocated in the constructor; <see cref="AddSample"/>, <see cref="Update"/> and
    /// <see cref="Sample"/> allocate nothing. Not thread-safe: one tracker per avatar.
    /// <para>In deferred mode (<see cref="DeferDecode"/>, the Unity runtime's) a tick stops before decode + IK and
    /// leaves a <see cref="DecodeRequest"/> that the caller decodes (one Burst job over every avatar) and hands back
    /// with <see cref="CompleteDecode"/>; the poses are bit-identical to the immediate mode's.</para>
    /// <para>Bad input, each with a fixed behaviour (counted in <see cref="Counters"/>):
    /// a sample with a NaN or infinite value, or a physically impossible one (a position farther than
    /// <see cref="MaxPositionMagnitude"/> from the origin, a timestamp beyond <see cref="MaxTimestampMagnitude"/>),
    /// is dropped and its device is untracked at the next tick;
    /// a sample dated more than <see cref="MaxSampleLead"/> ahead of the newest sample of any device is dropped
    /// (one glitched clock reading must not make every later sample look late and hide a teleport); if
    /// <see cref="FutureConfirmSamples"/> such samples of one device arrive in a row, each within
    /// <see cref="MaxSampleLead"/> of the one before, the device's clock really jumped (the app was paused) and the
    /// last one is accepted, re-anchoring that device (the others follow without delay, as they are no longer
    /// ahead); the first sample of a tracker has nothing to be ahead of and is taken as it is;
    /// a zero quaternion is replaced by the device's previous rotation (identity before any);
    /// a timestamp that repeats its device's newest, or goes back to or before the newest tick already run, is
    /// dropped (older samples that arrive late but before their tick are used);
    /// a controller with no sample for <see cref="BodyTrackerSettings.deviceTimeout"/> is untracked;
    /// an untracked, invalid or vanished head holds the last pose (velocities and the foot plant restart when it
    /// returns);
    /// a head jump over <see cref="BodyTrackerSettings.teleportDistance"/> between two samples is a teleport:
    /// the recurrent state resets to zeros, velocities restart at zero and planted feet are released;
    /// falling more than <see cref="BodyTrackerSettings.maxCatchUpTicks"/> behind skips to the newest tick.
    /// A model whose sizes do not match is refused by the constructor (ArgumentException).</para>
    /// </summary>
    public sealed class BodyTracker
    {
        const int DeviceCount = DevicePose.DeviceCount;

        /// <summary>Farthest a tracked device can be from the tracking origin (m): a play area, a building, a
        /// city block, not a float overflow. Positions beyond it are corrupt and are dropped.</summary>
        public const float MaxPositionMagnitude = 1e4f;
        /// <summary>Largest timestamp magnitude accepted (s): Unix time in seconds has room for centuries;
        /// beyond it tick arithmetic in double loses the 60 Hz grid.</summary>
        public const double MaxTimestampMagnitude = 1e10;
        /// <summary>How far ahead of the newest sample (of any device) a sample may be dated (s). Devices share
        /// one clock and report within a frame of each other; a device that resumes after a gap is still
        /// behind the devices that kept reporting.</summary>
        public const double MaxSampleLead = 1.0;
        /// <summary>Consecutive, mutually consistent samples of one device dated beyond
        /// <see cref="MaxSampleLead"/> after which the jump is believed.</summary>
        public const int FutureConfirmSamples = 3;

        readonly MotionSampler _sampler;
        readonly DeviceResampler _resampler = new DeviceResampler();
        readonly float[] _cond = new float[ConditionLayout.Size];
        readonly float[] _sample = new float[SampleLayout.Size];
        readonly float[] _planted = new float[SampleLayout.Size];
        readonly float[] _bodyFeatures = new float[BodyShape.ConditionFeatureCount];
        readonly double[] _lastTimestamp = new double[DeviceCount];
        readonly Quat[] _lastRotation = new Quat[DeviceCount];
        readonly Vec3[] _lastPosition = new Vec3[DeviceCount];
        readonly bool[] _hasSample = new bool[DeviceCount];
        readonly bool[] _invalidNextTick = new bool[DeviceCount];
        readonly int[] _aheadCount = new int[DeviceCount];
        readonly double[] _aheadTime = new double[DeviceCount];

        BodyTrackerSettings _settings;
        SignalBuilder _signals;
        FootPlanter _planter;
        readonly OneEuroState[] _filterState = new OneEuroState[SampleLayout.Size];
        TickClock _clock;
        bool _clockStarted, _originFixed;
        bool _headLost;
        bool _teleportPending;
        double _teleportAfter;

        BodyPose _previousPose, _currentPose;
        double _previousTime, _currentTime;
        int _poseCount;

        TrackerCounters _counters;
        TickTimings _timings;

        // Deferred mode: the ticks of this Update whose poses a caller decodes (at most the last two: only they
        // reach the interpolation), in tick order.
        const int MaxPending = 2;
        readonly PendingTick[] _pending = new PendingTick[MaxPending];
        int _pendingCount;
        bool _deferDecode;

        public BodyTracker(IRecurrentEncoder encoder, IDenoiser denoiser, MotionModelInfo info, in BodyTrackerSettings settings)
        {
            int steps = settings.samplingSteps > 0 ? settings.samplingSteps : (info != null ? info.DefaultSamplingSteps : 5);
            _sampler = new MotionSampler(encoder, denoiser, info, steps, settings.noiseSeed);
            _sampler.NoiseRefresh = settings.noiseRefresh;
            _settings = settings;
            if (!(_settings.teleportDistance > 0f)) _settings.teleportDistance = BodyTrackerSettings.DefaultTeleportDistance;
            if (!(_settings.deviceTimeout > 0.0)) _settings.deviceTimeout = BodyTrackerSettings.DefaultDeviceTimeout;
            if (_settings.maxCatchUpTicks < 1) _settings.maxCatchUpTicks = BodyTrackerSettings.DefaultMaxCatchUpTicks;
            SetShape(settings.shape);
            ResetInputs();
        }

        public ref readonly BodyTrackerSettings Settings => ref _settings;
        public TrackerCounters Counters => _counters;
        public TickTimings LastTimings => _timings;
        internal MotionSampler Sampler => _sampler;

        /// <summary>Whether at least one tick has produced a pose.</summary>
        public bool HasPose => _poseCount > 0;
        /// <summary>The newest tick's pose (rest pose at the origin before the first tick).</summary>
        public ref readonly BodyPose CurrentPose => ref _currentPose;
        /// <summary>Time of the newest tick (NaN before the first).</summary>
        public double CurrentTime => _poseCount > 0 ? _currentTime : double.NaN;
        /// <summary>Time of the next tick to run (NaN until the first head sample fixes the clock).</summary>
        public double NextTickTime => _clockStarted ? _clock.NextTime : double.NaN;
        /// <summary>The last tick's de-normalised sample (125 floats), as the network gave it (before the foot
        /// plant).</summary>
        public ReadOnlySpan<float> LastSample => _sample;
        /// <summary>The last tick's condition vector (69 floats).</summary>
        public ReadOnlySpan<float> LastCondition => _cond;

        public int SamplingSteps
        {
            get => _sampler.SamplingSteps;
            set => _sampler.SamplingSteps = value;
        }

        /// <summary>
        /// Deferred mode: a tick stops before decode + IK and leaves a <see cref="DecodeRequest"/>
        /// (<see cref="PendingDecodeCount"/>, <see cref="PendingDecode"/>); the caller decodes it
        /// (<see cref="DecodeRequest.Decode"/>, e.g. in one Burst job over every avatar) and hands the poses back with
        /// <see cref="CompleteDecode"/>, after which <see cref="CurrentPose"/> and <see cref="Sample"/> are exactly what
        /// the immediate mode gives. Until then they show the previous state. Ticks that ran in one
        /// <see cref="Update"/> before its last two are not decoded (the interpolation never reaches them); the foot
        /// plant and the recurrent state still see every tick. Switching the mode completes pending ticks first.
        /// </summary>
        public bool DeferDecode
        {
            get => _deferDecode;
            set
            {
                if (value == _deferDecode) return;
                CompletePendingInline();
                _deferDecode = value;
            }
        }

        /// <summary>Decode requests waiting for <see cref="CompleteDecode"/> (0 to 2; always 0 in immediate mode).</summary>
        public int PendingDecodeCount => _pendingCount;

        /// <summary>The <paramref name="index"/>-th pending request, oldest first.</summary>
        public ref readonly DecodeRequest PendingDecode(int index)
        {
            if ((uint)index >= (uint)_pendingCount) throw new ArgumentOutOfRangeException(nameof(index));
            return ref _pending[index].request;
        }

        /// <summary>
        /// Hands back the poses decoded from the pending requests (<paramref name="decoded"/>[i] from
        /// <see cref="PendingDecode"/>(i)) and makes them the tracker's poses, in tick order. A span shorter than
        /// <see cref="PendingDecodeCount"/> is refused (ArgumentException) and nothing changes.
        /// </summary>
        public void CompleteDecode(ReadOnlySpan<BodyPose> decoded)
        {
            if (decoded.Length < _pendingCount)
                throw new ArgumentException($"{_pendingCount} poses pending, {decoded.Length} given", nameof(decoded));
            for (int i = 0; i < _pendingCount; i++) PushPose(decoded[i], _pending[i].time);
            _pendingCount = 0;
        }

        /// <summary>Decodes pending requests on the calling thread (the fallback when nobody completed them).</summary>
        public void CompletePendingInline()
        {
            for (int i = 0; i < _pendingCount; i++)
            {
                BodyPose pose = default;
                DecodeRequest.Decode(_pending[i].request, ref pose);
                PushPose(pose, _pending[i].time);
            }
            _pendingCount = 0;
        }

        /// <summary>Changes the user's body (condition features, decoding); invalid shapes become the default.</summary>
        public void SetShape(in BodyShape shape)
        {
            _settings.shape = shape.IsValid ? shape : BodyShape.Default;
            _settings.shape.WriteConditionFeatures(_bodyFeatures);
            if (_poseCount == 0) _currentPose = BodyPose.Rest(_settings.shape, Vec3.Zero);
        }

        public void SetIk(in IkSettings ik) => _settings.ik = ik;

        /// <summary>
        /// Ticks at <c>origin + k/60</c>. Without a call the first head sample's time is the origin; sessions with
        /// ground truth pass its first frame time so ticks and truth frames coincide.
        /// </summary>
        public void SetTickOrigin(double origin)
        {
            _clock = new TickClock(origin);
            _clockStarted = true;
            _originFixed = true;
        }

        /// <summary>A new session: recurrent state, noise stream, device history, poses and counters.</summary>
        public void Reset() => Reset(_sampler.NoiseSeed);

        /// <summary>A new session whose initial noise comes from <paramref name="noiseSeed"/>.</summary>
        public void Reset(ulong noiseSeed)
        {
            _settings.noiseSeed = noiseSeed;
            _sampler.Restart(noiseSeed);
            ResetInputs();
            _counters = default;
            _timings = default;
            _pendingCount = 0;
            _poseCount = 0;
            _currentPose = BodyPose.Rest(_settings.shape, Vec3.Zero);
            _previousPose = _currentPose;
            if (!_originFixed) _clockStarted = false;
            else _clock.nextIndex = 0;
        }

        void ResetInputs()
        {
            _resampler.Clear();
            ResetContinuity();
            for (int d = 0; d < DeviceCount; d++)
            {
                _lastTimestamp[d] = double.NegativeInfinity;
                _lastRotation[d] = Quat.Identity;
                _lastPosition[d] = Vec3.Zero;
                _hasSample[d] = false;
                _invalidNextTick[d] = false;
                _aheadCount[d] = 0;
            }
            _headLost = false;
            _teleportPending = false;
        }

        /// <summary>Adds one device sample; returns false when it was dropped (see the class remarks).</summary>
        public bool AddSample(Device device, in DevicePose sample)
        {
            int d = (int)device;
            if (d < 0 || d >= DeviceCount) return false;
            if (!IsFinite(sample.timestamp) || !sample.position.IsFinite || !sample.rotation.IsFinite)
            {
                _counters.droppedNonFinite++;
                _invalidNextTick[d] = true;
                return false;
            }
            if (!(System.Math.Abs(sample.timestamp) <= MaxTimestampMagnitude)
                || !(sample.position.LengthSquared <= MaxPositionMagnitude * MaxPositionMagnitude))
            {
                _counters.droppedOutOfRange++;
                _invalidNextTick[d] = true;
                return false;
            }
            if (IsFarAhead(d, sample.timestamp))
            {
                _counters.droppedAhead++;
                return false;
            }
            // Within a frame samples may arrive in any order; only a repeat, or a sample older than a tick already
            // run (it can no longer be used), is dropped.
            bool late = sample.timestamp <= _lastTimestamp[d];
            if (late && (sample.timestamp == _lastTimestamp[d] || (_poseCount > 0 && sample.timestamp <= _currentTime)))
            {
                _counters.droppedOutOfOrder++;
                return false;
            }
            DevicePose s = sample;
            if (!(s.rotation.LengthSquared > 1e-12f))
            {
                _counters.zeroRotations++;
                s.rotation = _lastRotation[d];
            }
            else s.rotation = Quat.NormalizeSafe(s.rotation);

            if (late)
            {
                _resampler.Add(device, s);
                _counters.acceptedSamples++;
                return true;
            }
            if (d == (int)Device.Head && s.isTracked)
            {
                if (_hasSample[d] && Vec3.Distance(s.position, _lastPosition[d]) > _settings.teleportDistance)
                {
                    // The ticks after the last pre-jump sample belong to the new place.
                    _teleportPending = true;
                    _teleportAfter = _lastTimestamp[d];
                }
                _lastPosition[d] = s.position;
                _hasSample[d] = true;
                if (!_clockStarted)
                {
                    _clock = new TickClock(s.timestamp);
                    _clockStarted = true;
                }
            }
            _lastTimestamp[d] = s.timestamp;
            _lastRotation[d] = s.rotation;
            _resampler.Add(device, s);
            _counters.acceptedSamples++;
            return true;
        }

        /// <summary>Whether a sample is dated too far ahead to be believed yet (see the class remarks).</summary>
        bool IsFarAhead(int d, double timestamp)
        {
            double newest = _lastTimestamp[0];
            for (int i = 1; i < DeviceCount; i++) newest = System.Math.Max(newest, _lastTimestamp[i]);
            // Before any sample (newest is negative infinity) nothing is ahead.
            if (!(timestamp - MaxSampleLead > newest) || double.IsNegativeInfinity(newest))
            {
                _aheadCount[d] = 0;
                return false;
            }
            bool follows = _aheadCount[d] > 0 && timestamp > _aheadTime[d] && timestamp - _aheadTime[d] <= MaxSampleLead;
            _aheadCount[d] = follows ? _aheadCount[d] + 1 : 1;
            _aheadTime[d] = timestamp;
            if (_aheadCount[d] < FutureConfirmSamples) return true;
            _aheadCount[d] = 0;
            return false;
        }

        /// <summary>
        /// Runs every tick due at or before <paramref name="now"/> (normally the time of the newest samples);
        /// returns how many ran. No tick runs before the first tracked head sample.
        /// </summary>
        public int Update(double now)
        {
            if (!BeginUpdate(now)) return 0;
            int ran = 0;
            while (BeginTick(now, ran))
            {
                ran++;
                if (!TickNeedsModel) continue;
                _sampler.Step(_cond, _sample);
                EndTick();
            }
            return ran;
        }

        // Update in phases, which BodyTrackerBatch interleaves over many trackers so that the model runs once per
        // stage for all of them: BeginUpdate, then per tick BeginTick (signals), the model (MotionSampler.Step, or
        // the batch's call filling Sampler and ModelSample) and EndTick (foot plant, decode or its request).

        /// <summary>The start of <see cref="Update"/>: false when no tick can run (no clock, a non-finite time).
        /// Completes last frame's requests and skips ticks when too far behind.</summary>
        internal bool BeginUpdate(double now)
        {
            if (!_clockStarted || !IsFinite(now)) return false;
            // A caller that never completed the last frame's requests still gets every pose, in order.
            CompletePendingInline();
            // In double: a wild timestamp must not overflow the tick arithmetic into an endless loop.
            double due = System.Math.Floor((now - _clock.origin) * TickClock.Rate + 1e-9) - _clock.nextIndex + 1;
            if (due > _settings.maxCatchUpTicks)
            {
                if (!(due < MaxTickIndex)) return false;
                long skip = (long)due - 1;
                _clock.nextIndex += skip;
                _counters.skippedTicks += skip;
                ResetContinuity();
            }
            return true;
        }

        /// <summary>Starts the next tick due at <paramref name="now"/> (<paramref name="ran"/> ticks already ran in this
        /// update); false when none is due. A tick without a head is held and complete at once; otherwise
        /// <see cref="TickNeedsModel"/> is true, the condition is built and <see cref="EndTick"/> must follow the
        /// model.</summary>
        internal bool BeginTick(double now, int ran)
        {
            if (ran > _settings.maxCatchUpTicks || !_clock.TryAdvance(now, out double t)) return false;
            _tick.time = t;
            _tick.start = Stopwatch.GetTimestamp();
            _tick.needsModel = false;
            _counters.ticks++;
            _resampler.SampleAll(t, out DevicePose head, out DevicePose left, out DevicePose right);
            bool headOk = head.isTracked && Present(0, t) && !_invalidNextTick[0];
            left.isTracked = left.isTracked && Present(1, t) && !_invalidNextTick[1];
            right.isTracked = right.isTracked && Present(2, t) && !_invalidNextTick[2];
            for (int d = 0; d < DeviceCount; d++) _invalidNextTick[d] = false;

            if (!headOk)
            {
                // Without the head there is no canonical frame: hold the pose rather than guess one.
                _counters.heldTicks++;
                _headLost = true;
                HoldPose(t);
                _timings = new TickTimings { signals = Stopwatch.GetTimestamp() - _tick.start };
                return true;
            }
            if (_headLost)
            {
                _headLost = false;
                ResetContinuity();
            }
            if (_teleportPending && t > _teleportAfter)
            {
                _teleportPending = false;
                _counters.teleports++;
                _sampler.ResetState();
                ResetContinuity();
            }
            _signals.Build(head, left, right, _bodyFeatures, _cond, out _tick.frame);
            _tick.head = head;
            _tick.left = left;
            _tick.right = right;
            _tick.signals = Stopwatch.GetTimestamp() - _tick.start;
            _tick.needsModel = true;
            return true;
        }

        /// <summary>Whether the tick begun last waits for the model (its condition is <see cref="ModelCondition"/>).</summary>
        internal bool TickNeedsModel => _tick.needsModel;
        /// <summary>The begun tick's condition (69 floats), the model's input.</summary>
        internal ReadOnlySpan<float> ModelCondition => _cond;
        /// <summary>Where the model's de-normalised sample goes (125 floats) before <see cref="EndTick"/>.</summary>
        internal Span<float> ModelSample => _sample;

        /// <summary>Ends the begun tick with the sample in <see cref="ModelSample"/>: foot plant, then the pose or its
        /// decode request. Model timings are the sampler's last ones.</summary>
        internal void EndTick()
        {
            if (!_tick.needsModel) return;
            _tick.needsModel = false;
            long t2 = Stopwatch.GetTimestamp();
            double t = _tick.time;
            Array.Copy(_sample, _planted, SampleLayout.Size);
            _planter.Apply(_planted, _tick.frame, _settings.ik.SanitizedFootPlantWeight);
            SampleFilter.Apply(_planted, _tick.frame, _filterState, _settings.ik.SanitizedOutputFilter, SampleFilter.TickSeconds);
            if (_deferDecode)
            {
                ref PendingTick slot = ref AppendPending(t);
                slot.request.SetSample(_planted);
                slot.request.frame = _tick.frame;
                slot.request.head = _tick.head;
                slot.request.left = _tick.left;
                slot.request.right = _tick.right;
                slot.request.shape = _settings.shape;
                slot.request.ik = _settings.ik;
            }
            else
            {
                BodyPose pose = default;
                PoseDecoder.Decode(_planted, _tick.frame, _tick.head, _tick.left, _tick.right, _settings.shape, _settings.ik, ref pose);
                PushPose(pose, t);
            }
            long t3 = Stopwatch.GetTimestamp();
            _timings = new TickTimings
            {
                signals = _tick.signals,
                encoder = _sampler.LastEncoderTicks,
                denoiser = _sampler.LastDenoiserTicks,
                decode = t3 - t2,
            };
        }

        /// <summary>Tick indices stay exact in double arithmetic below 2^52 (about 2.4 million years at 60 Hz).</summary>
        const double MaxTickIndex = 4503599627370496.0;

        /// <summary>A tick between <see cref="BeginTick"/> and <see cref="EndTick"/>.</summary>
        struct TickInProgress
        {
            public double time;
            public long start, signals;
            public bool needsModel;
            public CanonicalFrame frame;
            public DevicePose head, left, right;
        }

        TickInProgress _tick;

        /// <summary>What depends on the previous tick's signals: velocities, the planted feet and the output filter.</summary>
        void ResetContinuity()
        {
            _signals.Reset();
            _planter.Reset();
            SampleFilter.Reset(_filterState);
        }

        /// <summary>A tick without a head repeats the newest pose: in deferred mode the newest pending request
        /// (decoding it again gives the same pose), or the newest completed pose.</summary>
        void HoldPose(double t)
        {
            if (!_deferDecode) { PushPose(_currentPose, t); return; }
            if (_pendingCount == 0)
            {
                // Nothing pending: the completed pose can be pushed now without reordering anything.
                PushPose(_currentPose, t);
                return;
            }
            DecodeRequest previous = _pending[_pendingCount - 1].request;
            AppendPending(t).request = previous;
        }

        ref PendingTick AppendPending(double t)
        {
            if (_pendingCount == MaxPending)
            {
                // Only the last two ticks reach the interpolation; the older one is never shown.
                _pending[0] = _pending[1];
                _pendingCount--;
            }
            ref PendingTick slot = ref _pending[_pendingCount++];
            slot.time = t;
            return ref slot;
        }

        struct PendingTick
        {
            public double time;
            public DecodeRequest request;
        }

        bool Present(int d, double t) =>
            _resampler.Count((Device)d) > 0 && _resampler.NewestTime((Device)d) >= t - _settings.deviceTimeout;

        void PushPose(in BodyPose pose, double t)
        {
            _previousPose = _poseCount > 0 ? _currentPose : pose;
            _previousTime = _poseCount > 0 ? _currentTime : t;
            _currentPose = pose;
            _currentTime = t;
            if (_poseCount < 2) _poseCount++; // only "none, one, several" matters; never overflows
        }

        /// <summary>
        /// The pose at a display time between the last two ticks: root lerped, local rotations slerped, positions by
        /// FK (bones keep their lengths). Before the previous tick it is that tick's pose, after the newest the
        /// newest's (no extrapolation); render one tick behind for smooth motion. False (pose untouched) before
        /// the first tick.
        /// </summary>
        public bool Sample(double time, ref BodyPose pose)
        {
            if (_poseCount == 0) return false;
            double span = _currentTime - _previousTime;
            if (_poseCount == 1 || !(span > 0.0) || !(time < _currentTime)) { pose = _currentPose; return true; }
            if (!(time > _previousTime)) { pose = _previousPose; return true; }
            float a = (float)((time - _previousTime) / span);
            Span<Quat> local = stackalloc Quat[Skeleton.JointCount];
            for (int j = 0; j < Skeleton.JointCount; j++)
                local[j] = Quat.Slerp(_previousPose.Local(j), _currentPose.Local(j), a);
            Vec3 root = Vec3.Lerp(_previousPose.rootPosition, _currentPose.rootPosition, a);
            pose.SetFromLocal(_settings.shape, root, local);
            for (int c = 0; c < SampleLayout.ContactCount; c++)
                pose.SetContact(c, _previousPose.Contact(c) + (_currentPose.Contact(c) - _previousPose.Contact(c)) * a);
            return true;
        }

        static bool IsFinite(double v) => !double.IsNaN(v) && !double.IsInfinity(v);
    }
}
