using System;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>
    /// A synthetic session (a walk with waving controllers, devices at 72 Hz, ground truth at 60 Hz) and a tracker
    /// on fakes whose output depends on the encoder's tick count and on the controllers' tracked flags, so a replay
    /// that skipped a reset, a frame or an edit gives other poses.
    /// </summary>
    static class ReplayTestData
    {
        /// <summary>Counts ticks in its state; the context is the head's height, the controllers' masks and left position, and the count.</summary>
        sealed class TickEncoder : IRecurrentEncoder
        {
            public int InputSize => ConditionLayout.Size;
            public int StateSize => 1;
            public int ContextSize => 3;
            public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
            {
                nextState[0] = state[0] + 1f;
                context[0] = input[ConditionLayout.HeadPosition + 1];
                context[1] = input[ConditionLayout.LeftMask] + 2f * input[ConditionLayout.RightMask] + input[ConditionLayout.LeftPosition];
                context[2] = state[0];
            }
        }

        /// <summary>Clean sample from the condition: its context carries the tick count and the condition's first features.</summary>
        sealed class RecurrentDenoiser : IDenoiser
        {
            public int SampleSize => SampleLayout.Size;
            public int ConditionSize => 3;
            public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
            {
                for (int i = 0; i < clean.Length; i++)
                    clean[i] = 0.05f * MathF.Sin(0.1f * condition[2] + 0.3f * condition[0] + 0.7f * condition[1] + i);
            }
        }

        public static BodyTracker Tracker()
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = 2;
            settings.noiseSeed = 3;
            return new BodyTracker(new TickEncoder(), new RecurrentDenoiser(), MotionModelInfo.Identity(SampleLayout.Size), settings);
        }

        public static Vec3 Head(double t) => new Vec3((float)(0.4 * t), 1.6f + 0.02f * (float)Math.Sin(6 * t), (float)(0.1 * t));

        /// <summary>Samples of the three devices at 72 Hz from t0; ground truth (if any) at 60 Hz over the same span.</summary>
        public static Session Walk(double seconds, bool groundTruth = true, double t0 = 5.0, bool withHead = true)
        {
            var s = new Session();
            int n = (int)(seconds * 72);
            var samples = new System.Collections.Generic.List<DeviceSample>();
            for (int i = 0; i <= n; i++)
            {
                double t = t0 + i / 72.0;
                Vec3 h = Head(t);
                Quat facing = Quat.YawRotation(0.2f * (float)Math.Sin(t));
                if (withHead) samples.Add(new DeviceSample(0, new DevicePose(h, facing, true, t)));
                samples.Add(new DeviceSample(1, new DevicePose(h + new Vec3(-0.3f, -0.4f + 0.2f * (float)Math.Sin(3 * t), 0.2f), Quat.Identity, true, t)));
                samples.Add(new DeviceSample(2, new DevicePose(h + new Vec3(0.3f, -0.4f, 0.2f + 0.1f * (float)Math.Cos(2 * t)), Quat.Identity, true, t)));
            }
            s.samples = samples.ToArray();
            if (groundTruth)
            {
                int frames = (int)(seconds * 60) + 1;
                var times = new double[frames];
                var roots = new Vec3[frames];
                var joints = new Vec3[frames * Skeleton.JointCount];
                var rotations = new Quat[frames * Skeleton.JointCount];
                BodyShape shape = BodyShape.Default;
                for (int f = 0; f < frames; f++)
                {
                    times[f] = t0 + f / 60.0;
                    Vec3 h = Head(times[f]);
                    roots[f] = new Vec3(h.x, 0.95f, h.z);
                    for (int j = 0; j < Skeleton.JointCount; j++)
                    {
                        joints[f * Skeleton.JointCount + j] = shape.RestPosition(j) + new Vec3(h.x, 0f, h.z);
                        rotations[f * Skeleton.JointCount + j] = Quat.Identity;
                    }
                }
                s.SetGroundTruth(times, roots, joints, rotations);
            }
            return s;
        }

        public static Vec3[] Positions(in BodyPose pose)
        {
            var p = new Vec3[Skeleton.JointCount];
            pose.CopyPositions(p);
            return p;
        }

        /// <summary>Every frame's pose of a whole run, in order.</summary>
        public static BodyPose[] RunAll(SessionReplay replay)
        {
            var poses = new BodyPose[replay.FrameCount];
            replay.Run(null, r => poses[r.CurrentFrame] = r.CurrentPose);
            return poses;
        }

        public static bool Same(in BodyPose a, in BodyPose b)
        {
            if (!a.rootPosition.Equals(b.rootPosition)) return false;
            for (int j = 0; j < Skeleton.JointCount; j++)
                if (!a.Position(j).Equals(b.Position(j)) || !a.Local(j).Equals(b.Local(j))) return false;
            return true;
        }
    }
}
