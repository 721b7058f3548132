using System;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>
    /// The CLI's whole-session replay: the core's <see cref="SessionReplay"/> (the loop the editor's replay window
    /// shares; its summary states the replay rules) run from start to end with the evaluation mask of
    /// <see cref="MaskingMode"/>, collected into a <see cref="Reconstruction"/>. A session longer than
    /// <see cref="MaxSpanSeconds"/> is refused (exit code 2) before anything is allocated.
    /// </summary>
    public static class SessionReconstructor
    {
        public const double MaxSpanSeconds = SessionReplay.MaxSpanSeconds;

        /// <param name="seed">seeds both the evaluation mask and the diffusion noise of this session, as the
        /// trainer's evaluate does per clip (it passes its --seed plus the clip's index)</param>
        public static Reconstruction Run(string name, Session session, BodyTracker tracker, MaskingMode masking, ulong seed,
            params MetricAccumulator[] metrics)
        {
            CheckTimeSpan(name, session);
            // Only the current pose is kept: the Reconstruction holds what the CLI's outputs need per frame.
            var replay = new SessionReplay(session, tracker, seed, cachePoses: false);
            int frames = replay.FrameCount;
            var rec = new Reconstruction
            {
                Name = name,
                Frames = frames,
                Times = replay.FrameTimes.ToArray(),
                Joints = new Vec3[frames * Skeleton.JointCount],
                LocalRotations = new Quat[frames * Skeleton.JointCount],
                Roots = new Vec3[frames],
                Devices = new Vec3[frames * 3],
                DeviceTracked = new bool[frames * 3],
                HasGroundTruth = session.HasGroundTruth,
            };
            if (frames > 0)
            {
                var left = new bool[frames];
                var right = new bool[frames];
                ControllerMasking.Fill(masking, seed, left, right);
                replay.SetEvaluationMask(left, right);
            }
            replay.Run(metrics, r =>
            {
                int f = r.CurrentFrame;
                ref readonly BodyPose bp = ref r.CurrentPose;
                bp.CopyPositions(rec.Joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                bp.CopyLocalRotations(rec.LocalRotations.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
                rec.Roots[f] = bp.rootPosition;
                for (int d = 0; d < 3; d++)
                {
                    rec.Devices[3 * f + d] = r.DevicePosition(f, (Device)d, out bool tracked);
                    rec.DeviceTracked[3 * f + d] = tracked;
                }
            });
            rec.Shape = tracker.Settings.shape;
            rec.FirstHeadRotation = replay.FirstHeadRotation;
            if (frames > 0) rec.Counters = tracker.Counters;
            return rec;
        }

        /// <summary>
        /// Refuses (exit code 2) a session whose frames, or without ground truth whose head samples, span more
        /// than <see cref="MaxSpanSeconds"/>: the replay has a tick per 1/60 s of that span.
        /// </summary>
        public static void CheckTimeSpan(string name, Session session)
        {
            string error = SessionReplay.TimeSpanError(session);
            if (error != null) throw CliError.Input($"{name}: {error}");
        }

        /// <summary>The recorded body shape, else the default body scaled to the recorded user height.</summary>
        public static BodyShape ShapeOf(Session session) => SessionReplay.ShapeOf(session);
    }
}
