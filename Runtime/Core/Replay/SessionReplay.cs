using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Replays a recorded session through a <see cref="BodyTracker"/> as a headset would deliver it, one frame at a
    /// time: the loop the CLI's evaluation and the editor's replay window share.
    /// <para>Rules: samples in recording order; ticks on the ground truth's frame times (so every prediction has its
    /// truth), or without ground truth every 1/60 s from the first to the last head sample; each tick run once the
    /// samples that bracket it have arrived (one tick of look-ahead, the latency of a live system). A sample dated
    /// far ahead of the stream (<see cref="BodyTracker.MaxSampleLead"/>) is delivered in its place in the recording,
    /// when it arrived, rather than held back until its date (which would hold back every sample after it); the
    /// tracker then drops it unless the samples after it confirm the jump.</para>
    /// <para>A controller's sample is delivered untracked on a frame (the frame nearest its time) where the
    /// evaluation mask (<see cref="SetEvaluationMask"/>) or the <see cref="TrackingLoss"/> edits switch it off; the
    /// metrics' HPE-masked counts those frames.</para>
    /// <para>The tracker is recurrent, so frame f depends on every frame before it: going back means a reset and a
    /// re-run from the start. With <c>cachePoses</c> every computed frame's pose is kept, so seeking anywhere already
    /// computed is free and only frames past the computed ones are run; changing the mask, the edits, the IK or the
    /// tracker's settings drops the cache (<see cref="Invalidate"/>). The replay is deterministic: the same session,
    /// seed, mask, edits and settings give the same poses whether reached by stepping, seeking or <see cref="Run"/>.</para>
    /// A session longer than <see cref="MaxSpanSeconds"/> is refused before anything is allocated.
    /// </summary>
    public sealed class SessionReplay
    {
        const double Lookahead = 1.0 / 60.0;
        const double TickRate = 60.0;

        /// <summary>Longest session replayed (s): longer than any real VR session (a long one is 1 to 2 hours),
        /// short enough that its per-frame arrays stay near a gigabyte. A longer span is a corrupt timestamp
        /// (one sample at 1e9 s would otherwise ask for billions of frames).</summary>
        public const double MaxSpanSeconds = 6 * 3600;

        readonly Session _session;
        readonly BodyTracker _tracker;
        readonly ulong _seed;
        readonly double[] _times;
        readonly BodyShape _shape;
        readonly bool _cachePoses;
        readonly TrackingLossEdits _edits = new TrackingLossEdits();

        bool[] _maskLeft, _maskRight;      // evaluation mask, null = tracked throughout
        readonly bool[] _left, _right;     // what the model sees: mask and edits combined
        bool _flagsStale = true;
        int _editsVersion = -1;

        BodyPose[] _poses;                 // cached frames [0, _computed) when caching
        BodyPose _current;
        readonly Vec3[] _devicePositions;  // per frame * 3
        readonly bool[] _deviceTracked;
        int _computed;                     // frames the tracker has run since the last reset
        int _frame = -1;                   // the frame shown (CurrentPose), -1 before the first
        bool _started;
        int _next;                         // next sample to deliver
        double _newest;
        readonly DevicePose[] _last = new DevicePose[3];
        Quat _firstHeadRotation = Quat.Identity;

        /// <summary>
        /// Prepares a replay of the session on the tracker (nothing runs yet). Refuses (<see cref="SessionReplayException"/>)
        /// a session whose span is longer than <see cref="MaxSpanSeconds"/>. A session without head samples and
        /// without ground truth has zero frames; <see cref="TryCreate"/> refuses it with a message.
        /// </summary>
        /// <param name="seed">seeds the diffusion noise (and, for the CLI, the evaluation mask) of this session, as
        /// the trainer's evaluate does per clip</param>
        /// <param name="cachePoses">keep every computed frame's pose (about 1 KB a frame) so that seeking back is
        /// free; without it only the current pose is kept and going back re-runs from the start</param>
        public SessionReplay(Session session, BodyTracker tracker, ulong seed, bool cachePoses = true)
        {
            _session = session ?? throw new ArgumentNullException(nameof(session));
            _tracker = tracker ?? throw new ArgumentNullException(nameof(tracker));
            string span = TimeSpanError(session);
            if (span != null) throw new SessionReplayException(span);
            _seed = seed;
            _cachePoses = cachePoses;
            _shape = ShapeOf(session);
            _times = session.HasGroundTruth ? session.frameTimes : TickTimes(session);
            int n = _times.Length;
            _left = new bool[n];
            _right = new bool[n];
            _devicePositions = new Vec3[n * 3];
            _deviceTracked = new bool[n * 3];
            _poses = cachePoses ? new BodyPose[Math.Min(n, 1024)] : null;
        }

        /// <summary>
        /// As the constructor, but a session that cannot be replayed gives false and a message instead of an
        /// exception: a span longer than <see cref="MaxSpanSeconds"/>, or no head samples (nothing drives the body).
        /// </summary>
        public static bool TryCreate(Session session, BodyTracker tracker, ulong seed, out SessionReplay replay, out string error,
            bool cachePoses = true)
        {
            replay = null;
            error = ValidationError(session);
            if (error == null && tracker == null) error = "no body tracker to replay the session with (the model did not load?)";
            if (error != null) return false;
            replay = new SessionReplay(session, tracker, seed, cachePoses);
            return true;
        }

        /// <summary>Why the session cannot be replayed (null when it can): null, a corrupt span, no head samples.</summary>
        public static string ValidationError(Session session)
        {
            if (session == null) return "no session";
            string span = TimeSpanError(session);
            if (span != null) return span;
            if (session.SampleCountOf((int)Device.Head) == 0)
                return "the session has no head samples: the headset drives the body, so there is nothing to replay. Record it again with the headset tracked.";
            return null;
        }

        public Session Session => _session;
        public BodyTracker Tracker => _tracker;
        public ulong Seed => _seed;
        /// <summary>The body the replay runs on: the recorded shape, else the default scaled to the user's height.</summary>
        public BodyShape Shape => _shape;
        public bool HasGroundTruth => _session.HasGroundTruth;
        public int FrameCount => _times.Length;
        /// <summary>Frame times (s, the session's clock): the ground truth's, or ticks every 1/60 s.</summary>
        public ReadOnlySpan<double> FrameTimes => _times;
        public double FrameTime(int frame) => _times[CheckFrame(frame)];
        /// <summary>Frames rate of the timeline (1/s): the session's body frame rate with ground truth, else 60.</summary>
        public double FrameRate => _session.HasGroundTruth && _session.metadata.bodyFrameRate > 0f ? _session.metadata.bodyFrameRate : TickRate;

        /// <summary>The frame shown (<see cref="CurrentPose"/>): -1 before the first step.</summary>
        public int CurrentFrame => _frame;
        /// <summary>Frames available without running the tracker (all frames up to this one, excluded).</summary>
        public int CachedFrames => _cachePoses ? _computed : (_frame >= 0 ? _frame + 1 : 0);
        public bool IsAtEnd => _frame == _times.Length - 1;
        public ref readonly BodyPose CurrentPose => ref _current;
        /// <summary>The tracker's counters since the last reset (a re-run starts them again).</summary>
        public TrackerCounters Counters => _tracker.Counters;
        /// <summary>The HMD's rotation at the first frame (identity before it ran).</summary>
        public Quat FirstHeadRotation => _firstHeadRotation;
        public bool CachesPoses => _cachePoses;

        /// <summary>Controller tracking switched off over frame ranges; an edit drops the cache at the next step or seek.</summary>
        public TrackingLossEdits TrackingLoss => _edits;

        /// <summary>
        /// The evaluation mask: per frame whether each controller's position is kept (null = kept throughout;
        /// arrays shorter than <see cref="FrameCount"/> keep the frames past their end). Drops the cache.
        /// </summary>
        public void SetEvaluationMask(bool[] leftTracked, bool[] rightTracked)
        {
            _maskLeft = leftTracked;
            _maskRight = rightTracked;
            _flagsStale = true;
            Invalidate();
        }

        /// <summary>Changes the tracker's IK (the inspector's tuning) and drops the cache.</summary>
        public void SetIk(in IkSettings ik)
        {
            _tracker.SetIk(ik);
            Invalidate();
        }

        /// <summary>Forgets the computed frames (the next step or seek resets the tracker and re-runs from the start).</summary>
        public void Invalidate()
        {
            _started = false;
            _computed = 0;
        }

        /// <summary>Whether the model saw the controller (1 left, 2 right) tracked at the frame: mask and edits combined.</summary>
        public bool ControllerTracked(Device controller, int frame)
        {
            RefreshFlags();
            CheckFrame(frame);
            if (controller == Device.LeftController) return _left[frame];
            if (controller == Device.RightController) return _right[frame];
            return true;
        }

        /// <summary>The device's last delivered position at a computed frame and whether it was tracked then.</summary>
        public Vec3 DevicePosition(int frame, Device device, out bool tracked)
        {
            CheckComputed(frame);
            int i = 3 * frame + (int)device;
            tracked = _deviceTracked[i];
            return _devicePositions[i];
        }

        /// <summary>
        /// The pose at a frame, computing the frames up to it if they are not cached (the current frame does not
        /// move). Without the cache only the current frame can be read: another is refused.
        /// </summary>
        public ref readonly BodyPose PoseAt(int frame)
        {
            CheckFrame(frame);
            SyncEdits();
            if (!_cachePoses)
            {
                if (frame != _frame) throw new SessionReplayException($"frame {frame} is not cached (this replay keeps only the current frame, {_frame}): Seek to it");
                return ref _current;
            }
            if (frame >= _computed) ComputeThrough(frame);
            return ref _poses[frame];
        }

        /// <summary>
        /// Shows the given frame: a cached frame at once; a later one by running the tracker on from the last
        /// computed frame; an earlier one without the cache by resetting and re-running from the start.
        /// </summary>
        public void Seek(int frame)
        {
            CheckFrame(frame);
            SyncEdits();
            if (_cachePoses)
            {
                if (frame >= _computed) ComputeThrough(frame);
                _current = _poses[frame];
            }
            else
            {
                if (!_started || frame < _computed - 1) Restart();
                while (_computed <= frame) RunFrame();
            }
            _frame = frame;
        }

        /// <summary>Shows the next frame; false (nothing changes) at the last frame or in an empty session.</summary>
        public bool Step()
        {
            if (_frame + 1 >= _times.Length) return false;
            Seek(_frame + 1);
            return true;
        }

        /// <summary>Shows the previous frame; false at the first frame (or before it).</summary>
        public bool StepBack()
        {
            if (_frame <= 0) return false;
            Seek(_frame - 1);
            return true;
        }

        /// <summary>Computes every frame of the range (cached when caching) and shows its last frame.</summary>
        public void RunRange(FrameRange range)
        {
            if (range.End > _times.Length) throw new ArgumentOutOfRangeException(nameof(range), $"{range} is past the replay's {_times.Length} frames");
            if (_cachePoses) { Seek(range.End - 1); return; }
            for (int f = range.Start; f < range.End; f++) Seek(f);
        }

        /// <summary>
        /// The whole session from a reset, frame by frame, each frame added to the metrics (against the ground
        /// truth, when the session has it; each accumulator's sequence begins here), calling <paramref name="onFrame"/>
        /// after each frame is shown. Leaves the replay at its last frame.
        /// </summary>
        public void Run(MetricAccumulator[] metrics, Action<SessionReplay> onFrame = null)
        {
            Invalidate();
            SyncEdits();
            int frames = _times.Length;
            if (frames == 0) { Restart(); return; }
            if (metrics != null) foreach (MetricAccumulator m in metrics) m.BeginSequence();
            Span<Vec3> pred = stackalloc Vec3[Skeleton.JointCount];
            for (int f = 0; f < frames; f++)
            {
                Seek(f);
                if (_session.HasGroundTruth && metrics != null && metrics.Length > 0)
                {
                    _current.CopyPositions(pred);
                    ReadOnlySpan<Vec3> truth = _session.JointPositionsOf(f);
                    foreach (MetricAccumulator m in metrics) m.Add(pred, truth, _left[f], _right[f]);
                }
                onFrame?.Invoke(this);
            }
        }

        /// <summary>
        /// The metrics of a range of frames against the ground truth, as if the range were a sequence of its own
        /// (velocities and jitter start within it). Computes the frames it needs (cached replays only). Refuses
        /// a session without ground truth and a range past the replay's frames (<see cref="SessionReplayException"/>).
        /// </summary>
        public MetricResults Metrics(FrameRange range)
        {
            if (!_session.HasGroundTruth)
                throw new SessionReplayException("the session has no ground truth (no recorded body): metrics need what the body really did. Record with the body's poses, or use a session made from motion capture.");
            if (range.End > _times.Length)
                throw new SessionReplayException($"frames {range} are past the replay's {_times.Length} frames");
            if (!_cachePoses)
                throw new SessionReplayException("metrics over a range need a replay that caches its poses (cachePoses: true)");
            SyncEdits();
            if (range.End > _computed) ComputeThrough(range.End - 1);
            var acc = new MetricAccumulator();
            Span<Vec3> pred = stackalloc Vec3[Skeleton.JointCount];
            for (int f = range.Start; f < range.End; f++)
            {
                _poses[f].CopyPositions(pred);
                acc.Add(pred, _session.JointPositionsOf(f), _left[f], _right[f]);
            }
            return acc.Result();
        }

        /// <summary>The cached poses of a range (for a bake), computing those not yet computed.</summary>
        public BodyPose[] Poses(FrameRange range)
        {
            if (range.End > _times.Length) throw new ArgumentOutOfRangeException(nameof(range), $"{range} is past the replay's {_times.Length} frames");
            if (!_cachePoses) throw new SessionReplayException("the poses of a range need a replay that caches its poses (cachePoses: true)");
            SyncEdits();
            if (range.End > _computed) ComputeThrough(range.End - 1);
            var result = new BodyPose[range.Count];
            Array.Copy(_poses, range.Start, result, 0, range.Count);
            return result;
        }

        // ---- the loop ------------------------------------------------------------------------------------------

        void SyncEdits()
        {
            if (_edits.Version == _editsVersion) return;
            _editsVersion = _edits.Version;
            _flagsStale = true;
            Invalidate();
        }

        void RefreshFlags()
        {
            SyncEdits();
            if (!_flagsStale) return;
            for (int f = 0; f < _left.Length; f++)
            {
                _left[f] = _maskLeft == null || f >= _maskLeft.Length || _maskLeft[f];
                _right[f] = _maskRight == null || f >= _maskRight.Length || _maskRight[f];
            }
            _edits.ApplyTo(Device.LeftController, _left);
            _edits.ApplyTo(Device.RightController, _right);
            _flagsStale = false;
        }

        void Restart()
        {
            RefreshFlags();
            _tracker.Reset(_seed);
            _tracker.SetShape(_shape);
            if (_times.Length > 0) _tracker.SetTickOrigin(_times[0]);
            _computed = 0;
            _next = 0;
            _newest = double.NegativeInfinity;
            for (int d = 0; d < 3; d++) _last[d] = default;
            _firstHeadRotation = Quat.Identity;
            _current = default;
            _frame = -1;
            _started = true;
        }

        void ComputeThrough(int frame)
        {
            if (!_started) Restart();
            if (_cachePoses && _poses.Length <= frame)
            {
                int size = _poses.Length;
                while (size <= frame) size = Math.Max(16, size * 2);
                Array.Resize(ref _poses, Math.Min(size, _times.Length));
            }
            while (_computed <= frame)
            {
                RunFrame();
                if (_cachePoses) _poses[_computed - 1] = _current;
            }
        }

        void RunFrame()
        {
            int f = _computed;
            double t = _times[f];
            DeviceSample[] samples = _session.samples;
            while (_next < samples.Length && ArrivalOf(samples[_next].pose.timestamp, _newest) <= t + Lookahead)
            {
                DeviceSample s = samples[_next++];
                if (s.device < 0 || s.device > 2) continue;
                DevicePose pose = s.pose;
                if (s.device > 0)
                {
                    int frame = FrameOf(pose.timestamp, _times[0], _times.Length);
                    if (!(s.device == 1 ? _left[frame] : _right[frame])) pose.isTracked = false;
                }
                if (_tracker.AddSample((Device)s.device, pose)) _newest = Math.Max(_newest, pose.timestamp);
                _last[s.device] = pose;
                if (s.device == 0 && f == 0) _firstHeadRotation = pose.rotation;
            }
            // A hair past the frame time so that float rounding of k/60 never leaves this frame's tick undone.
            _tracker.Update(t + 1e-7);
            if (_tracker.PendingDecodeCount > 0) _tracker.CompletePendingInline();
            _current = _tracker.CurrentPose;
            for (int d = 0; d < 3; d++)
            {
                _devicePositions[3 * f + d] = _last[d].position;
                _deviceTracked[3 * f + d] = _last[d].isTracked;
            }
            _computed = f + 1;
            _frame = f;
        }

        int CheckFrame(int frame)
        {
            if ((uint)frame >= (uint)_times.Length)
                throw new ArgumentOutOfRangeException(nameof(frame), frame, _times.Length == 0
                    ? "the replay has no frames (no head samples and no ground truth)"
                    : $"a frame of this replay is 0..{_times.Length - 1}");
            return frame;
        }

        void CheckComputed(int frame)
        {
            CheckFrame(frame);
            if (!_started || frame >= _computed)
                throw new SessionReplayException($"frame {frame} has not been computed yet (computed: {_computed}): Seek to it first");
        }

        /// <summary>When a recorded sample reaches the tracker: at its date, unless that is far ahead of every
        /// sample accepted so far (then it arrived with them, and only its date is wrong).</summary>
        static double ArrivalOf(double timestamp, double newest) =>
            !double.IsNegativeInfinity(newest) && !(timestamp - BodyTracker.MaxSampleLead <= newest) ? newest : timestamp;

        /// <summary>The frame nearest a time, clamped to the replay's frames.</summary>
        static int FrameOf(double time, double origin, int frames)
        {
            double f = Math.Floor((time - origin) * 60.0 + 0.5);
            if (!(f >= 0)) return 0;
            return f >= frames ? frames - 1 : (int)f;
        }

        /// <summary>
        /// Why a session's time span is corrupt (null when it is not): its frames, or without ground truth its head
        /// samples, span more than <see cref="MaxSpanSeconds"/> (the replay has a tick per 1/60 s of that span).
        /// </summary>
        public static string TimeSpanError(Session session)
        {
            double first = double.PositiveInfinity, lastT = double.NegativeInfinity;
            string what;
            if (session.HasGroundTruth)
            {
                what = "ground-truth frames";
                foreach (double t in session.frameTimes) { first = Math.Min(first, t); lastT = Math.Max(lastT, t); }
            }
            else
            {
                what = "head samples";
                foreach (DeviceSample s in session.samples)
                {
                    if (s.device != 0) continue;
                    first = Math.Min(first, s.pose.timestamp);
                    lastT = Math.Max(lastT, s.pose.timestamp);
                }
                if (double.IsPositiveInfinity(first)) return null; // no head sample: nothing to replay, said elsewhere
            }
            double span = lastT - first;
            if (span <= MaxSpanSeconds) return null;
            return FormattableString.Invariant(
                $"its {what} span {span:G4} s (t = {first:G6} to {lastT:G6}), more than the {MaxSpanSeconds / 3600:0} h a session may last; a timestamp is corrupt. Cut the session, or record it again.");
        }

        /// <summary>Without ground truth: ticks from the first to the last head sample.</summary>
        public static double[] TickTimes(Session session)
        {
            if (session.samples.Length == 0) return Array.Empty<double>();
            double first = double.PositiveInfinity, lastT = double.NegativeInfinity;
            foreach (DeviceSample s in session.samples)
            {
                if (s.device != 0) continue;
                first = Math.Min(first, s.pose.timestamp);
                lastT = Math.Max(lastT, s.pose.timestamp);
            }
            if (double.IsInfinity(first)) return Array.Empty<double>();
            int n = (int)Math.Floor((lastT - first) * 60.0 + 1e-9) + 1;
            var times = new double[n];
            for (int i = 0; i < n; i++) times[i] = first + i / 60.0;
            return times;
        }

        /// <summary>The recorded body shape, else the default body scaled to the recorded user height.</summary>
        public static BodyShape ShapeOf(Session session)
        {
            Vec3[] offsets = session.metadata.restOffsets;
            if (offsets != null && offsets.Length == Skeleton.JointCount)
            {
                BodyShape s = BodyShape.FromOffsets(offsets);
                if (s.IsValid) return s;
            }
            BodyShape d = BodyShape.Default;
            float h = session.metadata.userHeight;
            if (h > 0.5f && h < 2.5f)
            {
                float k = h / d.Height;
                for (int j = 1; j < Skeleton.JointCount; j++) d[j] = d[j] * k;
            }
            return d;
        }
    }
}
