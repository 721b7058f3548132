using System;

namespace EgoMDM.Core
{
    /// <summary>Parameters of a <see cref="BodyTracker"/>: sampling, IK, the user's body and the input guards.</summary>
    [Serializable]
    public struct BodyTrackerSettings
    {
        /// <summary>DDIM steps K per tick; 0 takes the model's default_sampling_steps (5).</summary>
        public int samplingSteps;
        /// <summary>Seed of the initial-noise stream (one Pcg32, 125 gaussians per tick).</summary>
        public ulong noiseSeed;
        /// <summary>Share of the initial noise redrawn each tick, 0..1 (0, the default: one draw per session,
        /// temporally coherent; 1: independent per frame). See <see cref="MotionSampler.NoiseRefresh"/>.</summary>
        public float noiseRefresh;
        public IkSettings ik;
        /// <summary>The user's rest skeleton; an invalid one is replaced by <see cref="BodyShape.Default"/>.</summary>
        public BodyShape shape;
        /// <summary>A head move larger than this between consecutive samples is a teleport (m).</summary>
        public float teleportDistance;
        /// <summary>A device whose newest sample is older than this at a tick has disappeared (s).</summary>
        public double deviceTimeout;
        /// <summary>More ticks than this behind (a pause, a hitch) are skipped rather than replayed.</summary>
        public int maxCatchUpTicks;

        public const float DefaultTeleportDistance = 1f;
        public const double DefaultDeviceTimeout = 0.25;
        public const int DefaultMaxCatchUpTicks = 30;

        public static BodyTrackerSettings Default => For(BodyShape.Default);

        public static BodyTrackerSettings For(in BodyShape shape) => new BodyTrackerSettings
        {
            samplingSteps = 0,
            noiseSeed = 0,
            noiseRefresh = 0f,
            ik = IkSettings.Default,
            shape = shape,
            teleportDistance = DefaultTeleportDistance,
            deviceTimeout = DefaultDeviceTimeout,
            maxCatchUpTicks = DefaultMaxCatchUpTicks,
        };
    }
}
