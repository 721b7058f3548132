using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The replay window's state, engine-free: a <see cref="ReplayTimeline"/> over a <see cref="SessionReplay"/>
    /// (the avatar), an optional second replay of the same session with another setting or model (a ghost), the
    /// ground truth as a ghost, the range the metrics are taken over, and simulated tracking loss applied to both
    /// replays. The window draws what this says and calls <see cref="Update"/> once per editor update.
    /// <para>The tracker is recurrent, so reaching a frame not yet computed means running every frame before it;
    /// <see cref="Update"/> computes at most <see cref="FrameBudget"/> frames per call and shows the frame once it is
    /// reached, so the editor stays responsive after a seek far ahead or an IK change (which drops the cache).</para>
    /// </summary>
    public sealed class ReplayWindowModel
    {
        /// <summary>Frames computed per <see cref="Update"/> at most.</summary>
        public const int DefaultFrameBudget = 8;

        FrameRange _range;
        bool _hasRange;
        MetricResults _metrics, _comparisonMetrics;
        string _metricsError;
        (FrameRange, int, SessionReplay, int, int)? _metricsStamp;
        int _stamp;

        public ReplayWindowModel(SessionReplay replay, SessionReplay comparison = null)
        {
            Replay = replay ?? throw new ArgumentNullException(nameof(replay));
            if (comparison != null && comparison.FrameCount != replay.FrameCount)
                throw new ArgumentException("the comparison replays another session (frame counts differ)", nameof(comparison));
            Comparison = comparison;
            Timeline = new ReplayTimeline(replay.FrameCount, replay.FrameRate);
            ShowGroundTruth = replay.HasGroundTruth;
            ShowComparison = comparison != null;
        }

        public SessionReplay Replay { get; }
        /// <summary>The second setting or model (a ghost), or null.</summary>
        public SessionReplay Comparison { get; private set; }
        public ReplayTimeline Timeline { get; }
        public int FrameBudget { get; set; } = DefaultFrameBudget;

        public bool ShowGroundTruth { get; set; }
        public bool ShowComparison { get; set; }
        public bool HasGroundTruth => Replay.HasGroundTruth;
        public int FrameCount => Replay.FrameCount;

        /// <summary>The frame the timeline is on (what the window should show once it is computed).</summary>
        public int TargetFrame => Timeline.Frame;
        /// <summary>The frame the avatar shows (-1 before the first).</summary>
        public int ShownFrame => Replay.CurrentFrame;
        /// <summary>True while frames before the target are still being computed.</summary>
        public bool IsCatchingUp => FrameCount > 0 && (Behind(Replay) || (Comparison != null && Behind(Comparison)));

        // A replay is behind when it shows another frame, or shows the target from before an edit or an IK change
        // dropped its computed frames (it still holds the old pose).
        bool Behind(SessionReplay r) => TargetFrame >= 0 && (r.CurrentFrame != TargetFrame || r.CachedFrames <= TargetFrame);
        /// <summary>How far the computation towards the target frame is (0..1; 1 when shown).</summary>
        public float CatchUpProgress => !IsCatchingUp ? 1f : Math.Min(1f, Replay.CachedFrames / (float)(TargetFrame + 1));

        /// <summary>Changes whenever what the window shows may have changed (frames, ranges, edits, settings).</summary>
        public int Version => _stamp;

        /// <summary>Replaces the comparison ghost (null removes it).</summary>
        public void SetComparison(SessionReplay comparison)
        {
            if (comparison != null && comparison.FrameCount != Replay.FrameCount)
                throw new ArgumentException("the comparison replays another session (frame counts differ)", nameof(comparison));
            Comparison = comparison;
            ShowComparison = comparison != null;
            if (comparison != null) CopyEdits(Replay.TrackingLoss, comparison.TrackingLoss);
            _stamp++;
        }

        /// <summary>
        /// Advances the timeline by the wall time (when playing) and computes towards its frame within the budget.
        /// True when the shown frame changed.
        /// </summary>
        public bool Update(double wallSeconds)
        {
            if (FrameCount == 0) return false;
            // While catching up the playhead waits, so that playing never outruns what can be shown.
            if (Timeline.IsPlaying && !IsCatchingUp) Timeline.Advance(wallSeconds);
            int before = ShownFrame, beforeComparison = Comparison?.CurrentFrame ?? -1;
            Pump(Replay);
            if (Comparison != null) Pump(Comparison);
            bool changed = ShownFrame != before || (Comparison != null && Comparison.CurrentFrame != beforeComparison);
            if (changed) _stamp++;
            return changed;
        }

        void Pump(SessionReplay replay)
        {
            int target = TargetFrame;
            if (!Behind(replay)) return;
            int reachable = replay.CachedFrames + Math.Max(1, FrameBudget) - 1;
            replay.Seek(Math.Min(target, reachable));
        }

        /// <summary>Computes and shows the target frame now, however many frames that takes (tests, bakes).</summary>
        public void Complete()
        {
            if (FrameCount == 0) return;
            Replay.Seek(TargetFrame);
            Comparison?.Seek(TargetFrame);
            _stamp++;
        }

        public void Play() => Timeline.Play();
        public void Pause() => Timeline.Pause();
        public void TogglePlay() { if (Timeline.IsPlaying) Timeline.Pause(); else Timeline.Play(); }
        public void Scrub(double normalized) { Timeline.Scrub(normalized); _stamp++; }
        public void SetFrame(int frame) { Timeline.SetFrame(frame); _stamp++; }
        public void StepFrames(int delta) { Timeline.StepFrames(delta); _stamp++; }

        /// <summary>The range the metrics are over: the marked range, or the whole session.</summary>
        public FrameRange PlayedRange => _hasRange ? _range : new FrameRange(0, FrameCount);
        public bool HasMarkedRange => _hasRange;

        /// <summary>Marks the range between two frames, both included, in either order (clamped to the session).</summary>
        public void MarkRange(int a, int b)
        {
            if (FrameCount == 0) return;
            int first = Clamp(Math.Min(a, b)), last = Clamp(Math.Max(a, b));
            _range = FrameRange.Inclusive(first, last);
            _hasRange = true;
            _stamp++;
        }

        /// <summary>Moves the marked range's start to the frame (its end stays, or becomes the last frame).</summary>
        public void MarkIn(int frame) => MarkRange(frame, _hasRange ? _range.End - 1 : FrameCount - 1);

        /// <summary>Moves the marked range's end to the frame, included (its start stays, or becomes 0).</summary>
        public void MarkOut(int frame) => MarkRange(_hasRange ? _range.Start : 0, frame);

        public void ClearRange() { _hasRange = false; _stamp++; }

        int Clamp(int f) => Math.Max(0, Math.Min(FrameCount - 1, f));

        /// <summary>Switches a controller off over a range of frames in the avatar and the comparison ghost.</summary>
        public void SimulateLoss(Device controller, FrameRange range)
        {
            if (controller == Device.Head) throw new ArgumentException("the head cannot be switched off: it drives the body", nameof(controller));
            var clamped = new FrameRange(Math.Max(0, range.Start), Math.Min(FrameCount, range.End));
            if (clamped.Count <= 0) return;
            Replay.TrackingLoss.Add(controller, clamped);
            Comparison?.TrackingLoss.Add(controller, clamped);
            DropFrames();
        }

        /// <summary>Switches the controller off over the marked range (the whole session without one).</summary>
        public void SimulateLossOverPlayedRange(Device controller) => SimulateLoss(controller, PlayedRange);

        public void ClearSimulatedLoss()
        {
            Replay.TrackingLoss.Clear();
            Comparison?.TrackingLoss.Clear();
            DropFrames();
        }

        // The replays drop their frames for an edit only at their next step; dropping them now lets Update see
        // that the shown frame is stale and compute it again within the budget.
        void DropFrames()
        {
            Replay.Invalidate();
            Comparison?.Invalidate();
            _stamp++;
        }

        /// <summary>New IK for the avatar (the inspector's tuning); the frames are computed again from the start.</summary>
        public void SetIk(in IkSettings ik)
        {
            Replay.SetIk(ik);
            _ikStamp++;
            _stamp++;
        }

        public void SetComparisonIk(in IkSettings ik)
        {
            if (Comparison == null) return;
            Comparison.SetIk(ik);
            _ikStamp++;
            _stamp++;
        }

        /// <summary>The recorded body's joints at a frame (empty without ground truth).</summary>
        public ReadOnlySpan<Vec3> GroundTruthJoints(int frame) =>
            HasGroundTruth && frame >= 0 && frame < FrameCount ? Replay.Session.JointPositionsOf(frame) : ReadOnlySpan<Vec3>.Empty;

        /// <summary>
        /// The avatar's (and the comparison's) metrics against the ground truth over <see cref="PlayedRange"/>,
        /// computing every frame up to the range's end (not budgeted: call it on request, not per update). False with
        /// the reason without ground truth.
        /// </summary>
        public bool TryGetMetrics(out MetricResults avatar, out MetricResults? comparison, out string error)
        {
            var stamp = MetricsStamp();
            if (!_metricsStamp.HasValue || !_metricsStamp.Value.Equals(stamp))
            {
                _metricsError = null;
                try
                {
                    _metrics = Replay.Metrics(PlayedRange);
                    if (Comparison != null) _comparisonMetrics = Comparison.Metrics(PlayedRange);
                }
                catch (SessionReplayException e) { _metricsError = e.Message; }
                _metricsStamp = MetricsStamp();
            }
            avatar = _metrics;
            comparison = Comparison != null && _metricsError == null ? _comparisonMetrics : (MetricResults?)null;
            error = _metricsError;
            return error == null;
        }

        // Metrics depend on the range, the edits and the settings, not on the frames shown while playing (which
        // change _stamp), so they have a stamp of their own.
        int _settingsStamp, _ikStamp;
        (FrameRange, int, SessionReplay, int, int) MetricsStamp() => (PlayedRange, Replay.TrackingLoss.Version, Comparison, _settingsStamp, _ikStamp);

        /// <summary>Tells the model that the avatar's or the comparison's settings changed outside it.</summary>
        public void SettingsChanged() { _settingsStamp++; _stamp++; }

        static void CopyEdits(TrackingLossEdits from, TrackingLossEdits to)
        {
            to.Clear();
            foreach (Device c in new[] { Device.LeftController, Device.RightController })
                foreach (FrameRange r in from.RangesOf(c)) to.Add(c, r);
        }
    }
}
