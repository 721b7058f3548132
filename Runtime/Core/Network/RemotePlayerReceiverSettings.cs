using System;

namespace EgoMDM.Core
{
    /// <summary>How a <see cref="RemotePlayerReceiver"/> plays a stream back (network-format.md, "Receiver").</summary>
    [Serializable]
    public struct RemotePlayerReceiverSettings
    {
        /// <summary>Playback delay (s) beyond the lowest one-way delay seen, when <see cref="adaptiveDelay"/> is off;
        /// the first delay when it is on.</summary>
        public double playbackDelay;
        /// <summary>Follow the network's jitter: the delay becomes the spread of the recent delays plus
        /// <see cref="delayMargin"/>, within [<see cref="minDelay"/>, <see cref="maxDelay"/>].</summary>
        public bool adaptiveDelay;
        public double minDelay;
        public double maxDelay;
        /// <summary>Added to the jitter spread: about a frame, so that the frame after the playback time is
        /// usually there to interpolate towards.</summary>
        public double delayMargin;
        /// <summary>How fast the playback lag may change, as a fraction of elapsed time (0.05: playback runs at 95
        /// to 105 % speed while it adapts); playback never goes backwards.</summary>
        public double delaySlewRate;
        /// <summary>How long past the newest frame the devices are extrapolated (s); beyond, they read untracked
        /// (controllers masked, the head lost: the tracker holds the pose).</summary>
        public double maxExtrapolation;
        /// <summary>Two frames further apart than this (s) are not interpolated: the time between is a gap.</summary>
        public double maxInterpolationGap;
        /// <summary>A frame dated further than this (s) from the sender's estimated clock is refused, unless
        /// <see cref="ClockJumpConfirmFrames"/> consistent ones in a row show the sender's clock really jumped.</summary>
        public double maxClockJump;

        public const int ClockJumpConfirmFrames = 3;
        /// <summary>Frames the buffer holds (oldest pushed out beyond).</summary>
        public const int Capacity = 64;
        /// <summary>Recent frames whose one-way delays estimate the clock offset and the jitter.</summary>
        public const int DelayWindow = 128;
        /// <summary>Fastest a device is extrapolated (m/s): an arm's swing, not a glitch's.</summary>
        public const float MaxExtrapolationSpeed = 10f;

        public static RemotePlayerReceiverSettings Default => new RemotePlayerReceiverSettings
        {
            playbackDelay = 0.1,
            adaptiveDelay = true,
            minDelay = 0.02,
            maxDelay = 0.3,
            delayMargin = 0.02,
            delaySlewRate = 0.05,
            maxExtrapolation = 0.1,
            maxInterpolationGap = 0.25,
            maxClockJump = 1.0,
        };

        /// <summary>Settings with every out-of-range field replaced by its default.</summary>
        public readonly RemotePlayerReceiverSettings Sanitized()
        {
            RemotePlayerReceiverSettings d = Default, s = this;
            if (!(s.playbackDelay >= 0 && s.playbackDelay <= 10)) s.playbackDelay = d.playbackDelay;
            if (!(s.minDelay >= 0 && s.minDelay <= 10)) s.minDelay = d.minDelay;
            if (!(s.maxDelay >= s.minDelay && s.maxDelay <= 10)) s.maxDelay = Math.Max(s.minDelay, d.maxDelay);
            if (!(s.delayMargin >= 0 && s.delayMargin <= 1)) s.delayMargin = d.delayMargin;
            if (!(s.delaySlewRate > 0 && s.delaySlewRate < 1)) s.delaySlewRate = d.delaySlewRate;
            if (!(s.maxExtrapolation >= 0 && s.maxExtrapolation <= 10)) s.maxExtrapolation = d.maxExtrapolation;
            if (!(s.maxInterpolationGap > 0 && s.maxInterpolationGap <= 10)) s.maxInterpolationGap = d.maxInterpolationGap;
            if (!(s.maxClockJump > 0 && s.maxClockJump <= 100)) s.maxClockJump = d.maxClockJump;
            return s;
        }
    }
}
