using System;

namespace EgoMDM.Core
{
    /// <summary>Cost of the last tick per stage, in <see cref="System.Diagnostics.Stopwatch"/> ticks.</summary>
    [Serializable]
    public struct TickTimings
    {
        /// <summary>Resampling the devices and building the condition.</summary>
        public long signals;
        /// <summary>The recurrent encoder step.</summary>
        public long encoder;
        /// <summary>All K denoiser calls and the DDIM updates.</summary>
        public long denoiser;
        /// <summary>Decoding the sample and the analytical limb IK.</summary>
        public long decode;

        public readonly long Total => signals + encoder + denoiser + decode;
    }
}
