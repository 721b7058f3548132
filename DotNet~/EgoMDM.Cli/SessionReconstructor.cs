using System;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>
    /// Replays a recorded session through a <see cref="BodyTracker"/> as a headset would deliver it: samples in
    /// recording order, ticks on the ground truth's frame times (so every prediction has its truth), each tick run
    /// once the samples that bracket it have arrived (one tick of look-ahead, the latency of a live system).
    /// Evaluation masking clears the controllers' tracked flags on the masked frames before the tracker sees them.
    /// A sample dated far ahead of the stream (<see cref="BodyTracker.MaxSampleLead"/>) is delivered in its place
    /// in the recording, when it arrived, rather than held back until its date (which would hold back every
    /// sample after it); the tracker then drops it unless the samples after it confirm the jump.
    /// A session longer than <see cref="MaxSpanSeconds"/> is refused before anything is allocated.
    /// </summary>
    public static class SessionReconstructor
    {
        const double Lookahead = 1.0 / 60.0;

        /// <summary>Longest session replayed (s): longer than any real VR session (a long one is 1 to 2 hours),
        /// short enough that its per-frame arrays stay near a gigabyte. A longer span is a corrupt timestamp
        /// (one sample at 1e9 s would otherwise ask for billions of frames).</summary>
        public const double MaxSpanSeconds = 6 * 3600;

        /// <param name="seed">seeds both the evaluation mask and the diffusion noise of this session, as the
        /// trainer's evaluate does per clip (it passes its --seed plus the clip's index)</param>
        public static Reconstruction Run(string name, Session session, BodyTracker tracker, MaskingMode masking, ulong seed,
            params MetricAccumulator[] metrics)
        {
            CheckTimeSpan(name, session);
            BodyShape shape = ShapeOf(session);
            tracker.Reset(seed);
            tracker.SetShape(shape);

            double[] times = session.HasGroundTruth ? session.frameTimes : TickTimes(session);
            int frames = times.Length;
            var rec = new Reconstruction
            {
                Name = name,
                Frames = frames,
                Times = times,
                Joints = new Vec3[frames * Skeleton.JointCount],
                LocalRotations = new Quat[frames * Skeleton.JointCount],
                Roots = new Vec3[frames],
                Devices = new Vec3[frames * 3],
                DeviceTracked = new bool[frames * 3],
                HasGroundTruth = session.HasGroundTruth,
                Shape = tracker.Settings.shape,
            };
            if (frames == 0) return rec;

            var left = new bool[frames];
            var right = new bool[frames];
            ControllerMasking.Fill(masking, seed, left, right);
            tracker.SetTickOrigin(times[0]);

            foreach (MetricAccumulator m in metrics) m.BeginSequence();
            DeviceSample[] samples = session.samples;
            int next = 0;
            double newest = double.NegativeInfinity;
            var last = new DevicePose[3];
            Span<Vec3> pred = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> local = stackalloc Quat[Skeleton.JointCount];
            for (int f = 0; f < frames; f++)
            {
                double t = times[f];
                while (next < samples.Length && ArrivalOf(samples[next].pose.timestamp, newest) <= t + Lookahead)
                {
                    DeviceSample s = samples[next++];
                    if (s.device < 0 || s.device > 2) continue;
                    DevicePose pose = s.pose;
                    if (s.device > 0)
                    {
                        int frame = FrameOf(pose.timestamp, times[0], frames);
                        if (!(s.device == 1 ? left[frame] : right[frame])) pose.isTracked = false;
                    }
                    if (tracker.AddSample((Device)s.device, pose)) newest = Math.Max(newest, pose.timestamp);
                    last[s.device] = pose;
                    if (s.device == 0 && f == 0) rec.FirstHeadRotation = pose.rotation;
                }
                // A hair past the frame time so that float rounding of k/60 never leaves this frame's tick undone.
                tracker.Update(t + 1e-7);
                ref readonly BodyPose bp = ref tracker.CurrentPose;
                bp.CopyPositions(pred);
                bp.CopyLocalRotations(local);
                pred.CopyTo(rec.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                local.CopyTo(rec.LocalRotations.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                rec.Roots[f] = bp.rootPosition;
                for (int d = 0; d < 3; d++)
                {
                    rec.Devices[3 * f + d] = last[d].position;
                    rec.DeviceTracked[3 * f + d] = last[d].isTracked;
                }
                if (session.HasGroundTruth)
                    foreach (MetricAccumulator m in metrics) m.Add(pred, session.JointPositionsOf(f), left[f], right[f]);
            }
            rec.Counters = tracker.Counters;
            return rec;
        }

        /// <summary>When a recorded sample reaches the tracker: at its date, unless that is far ahead of every
        /// sample accepted so far (then it arrived with them, and only its date is wrong).</summary>
        static double ArrivalOf(double timestamp, double newest) =>
            !double.IsNegativeInfinity(newest) && !(timestamp - BodyTracker.MaxSampleLead <= newest) ? newest : timestamp;

        /// <summary>
        /// Refuses (exit code 2) a session whose frames, or without ground truth whose head samples, span more
        /// than <see cref="MaxSpanSeconds"/>: the replay has a tick per 1/60 s of that span.
        /// </summary>
        public static void CheckTimeSpan(string name, Session session)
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
                if (double.IsPositiveInfinity(first)) return; // no head sample: nothing to replay, said elsewhere
            }
            double span = lastT - first;
            if (span <= MaxSpanSeconds) return;
            throw CliError.Input(FormattableString.Invariant(
                $"{name}: its {what} span {span:G4} s (t = {first:G6} to {lastT:G6}), more than the {MaxSpanSeconds / 3600:0} h a session may last; a timestamp is corrupt. Cut the session, or record it again."));
        }

        static int FrameOf(double time, double origin, int frames)
        {
            double f = Math.Floor((time - origin) * 60.0 + 0.5);
            if (!(f >= 0)) return 0;
            return f >= frames ? frames - 1 : (int)f;
        }

        /// <summary>Without ground truth: ticks from the first to the last sample.</summary>
        static double[] TickTimes(Session session)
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
