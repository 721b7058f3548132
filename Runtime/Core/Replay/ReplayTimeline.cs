using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The replay window's playhead, engine-free: a position in frames that playing advances by wall time times
    /// the speed, scrubbing sets from a 0..1 slider, and stepping moves by whole frames.
    /// <para>Frame f is shown while the position is in [f, f + 1): playing at 1x shows each frame for one frame
    /// interval. Without looping, playing stops on reaching the last frame (the position is clamped to it); with
    /// looping the position wraps modulo the frame count, so frame 0 follows the last frame's interval. A
    /// session with no frames has <see cref="Frame"/> -1 and never plays.</para>
    /// <para>The speed is 0.1x to 4x; a negative, zero, non-finite or out-of-range speed is refused
    /// (ArgumentOutOfRangeException) and the speed stays as it was. Changing it while playing keeps the position:
    /// only what comes after runs at the new speed.</para>
    /// </summary>
    public sealed class ReplayTimeline
    {
        public const double MinSpeed = 0.1;
        public const double MaxSpeed = 4.0;
        // A position within this of a whole frame counts as that frame (float sums of k/60 never show frame k - 1).
        const double FrameEpsilon = 1e-6;

        double _position;
        double _speed = 1.0;

        /// <param name="frameCount">frames of the replay (0 allowed)</param>
        /// <param name="frameRate">frames per second of the replay (positive, finite)</param>
        public ReplayTimeline(int frameCount, double frameRate = 60.0)
        {
            if (frameCount < 0) throw new ArgumentOutOfRangeException(nameof(frameCount), frameCount, "a frame count is 0 or more");
            if (!(frameRate > 0) || double.IsInfinity(frameRate))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "a frame rate is a positive number of frames per second");
            FrameCount = frameCount;
            FrameRate = frameRate;
        }

        public int FrameCount { get; }
        public double FrameRate { get; }
        /// <summary>Length of the timeline (s): frame count over frame rate (the last frame is shown for one interval).</summary>
        public double Duration => FrameCount / FrameRate;
        public bool IsPlaying { get; private set; }
        public bool Loop { get; set; }

        /// <summary>The playhead in frames, [0, FrameCount - 1] (0 for an empty timeline).</summary>
        public double Position => _position;
        /// <summary>The playhead in seconds from the first frame.</summary>
        public double Time => _position / FrameRate;

        /// <summary>The frame shown: floor of the position, -1 for an empty timeline.</summary>
        public int Frame
        {
            get
            {
                if (FrameCount == 0) return -1;
                int f = (int)Math.Floor(_position + FrameEpsilon);
                return f >= FrameCount ? FrameCount - 1 : f;
            }
        }

        /// <summary>Play speed, <see cref="MinSpeed"/> to <see cref="MaxSpeed"/>; anything else is refused.</summary>
        public double Speed
        {
            get => _speed;
            set
            {
                if (!(value >= MinSpeed && value <= MaxSpeed))
                    throw new ArgumentOutOfRangeException(nameof(value), value,
                        FormattableString.Invariant($"the play speed is {MinSpeed}x to {MaxSpeed}x (a replay does not run backwards: step back instead)"));
                _speed = value;
            }
        }

        /// <summary>Starts playing; at the last frame without looping, from the first. Nothing for an empty timeline.</summary>
        public void Play()
        {
            if (FrameCount == 0) return;
            if (!Loop && Frame == FrameCount - 1) _position = 0;
            IsPlaying = true;
        }

        public void Pause() => IsPlaying = false;

        /// <summary>Pauses and goes back to the first frame.</summary>
        public void Stop()
        {
            IsPlaying = false;
            _position = 0;
        }

        /// <summary>
        /// Advances a playing timeline by wall-clock seconds times the speed and returns the frame to show. A paused
        /// timeline, a negative or non-finite delta, or an empty timeline does not move.
        /// </summary>
        public int Advance(double wallSeconds)
        {
            if (!IsPlaying || FrameCount == 0 || !(wallSeconds > 0) || double.IsInfinity(wallSeconds)) return Frame;
            double p = _position + wallSeconds * _speed * FrameRate;
            if (Loop)
            {
                p %= FrameCount;
            }
            else if (p >= FrameCount - 1)
            {
                p = FrameCount - 1;
                IsPlaying = false;
            }
            _position = p;
            return Frame;
        }

        /// <summary>The frame a slider value (0 = first frame, 1 = last) lands on, rounded to the nearest; clamped.</summary>
        public int FrameAtScrub(double normalized)
        {
            if (FrameCount == 0) return -1;
            if (double.IsNaN(normalized)) normalized = 0;
            double x = Math.Max(0.0, Math.Min(1.0, normalized));
            return (int)Math.Floor(x * (FrameCount - 1) + 0.5);
        }

        /// <summary>The slider value of a frame (0 for the first, 1 for the last; 0 when there is one frame or none).</summary>
        public double ScrubOf(int frame) => FrameCount <= 1 ? 0.0 : Math.Max(0, Math.Min(frame, FrameCount - 1)) / (double)(FrameCount - 1);

        /// <summary>Moves the playhead to the frame a slider value lands on (playing goes on from there); returns it.</summary>
        public int Scrub(double normalized)
        {
            int f = FrameAtScrub(normalized);
            if (f >= 0) _position = f;
            return f;
        }

        /// <summary>Moves the playhead to a frame (clamped to the timeline); returns the frame shown.</summary>
        public int SetFrame(int frame)
        {
            if (FrameCount == 0) return -1;
            _position = Math.Max(0, Math.Min(frame, FrameCount - 1));
            return Frame;
        }

        /// <summary>
        /// Pauses and moves by whole frames (negative = back): clamped at the ends, or wrapping around when looping.
        /// Returns the frame shown.
        /// </summary>
        public int StepFrames(int delta)
        {
            IsPlaying = false;
            if (FrameCount == 0) return -1;
            long f = (long)Frame + delta;
            if (Loop) f = ((f % FrameCount) + FrameCount) % FrameCount;
            else f = Math.Max(0, Math.Min(f, FrameCount - 1));
            _position = f;
            return (int)f;
        }
    }
}
