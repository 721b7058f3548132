using System;

namespace EgoMDM.Core
{
    /// <summary>The state of one <see cref="OneEuroFilter"/> channel: blittable, <c>default</c> is a fresh channel.</summary>
    internal struct OneEuroState
    {
        /// <summary>The previous output.</summary>
        public float value;
        /// <summary>The previous filtered speed (units per second).</summary>
        public float speed;
        /// <summary>Whether <see cref="value"/> holds a previous output (0 or 1; a byte keeps the struct blittable).</summary>
        public byte initialized;
    }

    /// <summary>
    /// The One Euro filter (Casiez, Roussel and Vogel, CHI 2012) on one scalar channel, causal and allocation-free:
    /// <c>dx = (x - x̂_prev) / dt</c>, <c>dx̂ = lowpass(dx, derivativeCutoff)</c>,
    /// <c>fc = minCutoff + beta |dx̂|</c>, <c>x̂ = lowpass(x, fc)</c>, with the exponential smoothing
    /// <c>lowpass(x, fc) = a x + (1 - a) prev</c>, <c>a = 1 / (1 + tau / dt)</c>, <c>tau = 1 / (2 pi fc)</c>.
    /// The first sample passes through (speed 0). Training~/egomdm_train/smoothing.py mirrors it in float32;
    /// Tests/Golden/filter.txt checks that they agree.
    /// </summary>
    internal static class OneEuroFilter
    {
        /// <summary>The smoothing factor of a first-order low-pass at <paramref name="cutoff"/> Hz sampled every
        /// <paramref name="dt"/> s.</summary>
        public static float Alpha(float cutoff, float dt)
        {
            float tau = 1f / (2f * MathF.PI * cutoff);
            return 1f / (1f + tau / dt);
        }

        /// <summary>Filters one sample. Fallbacks, no exceptions: a non-finite sample passes through and restarts
        /// the channel (the next finite sample passes through too); a non-finite or non-positive
        /// <paramref name="dt"/> passes the sample through and restarts. Parameters are expected sanitised
        /// (<see cref="OutputFilterSettings.Sanitized"/>).</summary>
        public static float Step(ref OneEuroState s, float x, float dt, float minCutoff, float beta, float derivativeCutoff)
        {
            if (!float.IsFinite(x) || !(dt > 0f) || !float.IsFinite(dt))
            {
                s = default;
                return x;
            }
            if (s.initialized == 0)
            {
                s.value = x;
                s.speed = 0f;
                s.initialized = 1;
                return x;
            }
            float dx = (x - s.value) / dt;
            float ad = Alpha(derivativeCutoff, dt);
            float speed = ad * dx + (1f - ad) * s.speed;
            float cutoff = minCutoff + beta * MathF.Abs(speed);
            float a = Alpha(cutoff, dt);
            float y = a * x + (1f - a) * s.value;
            if (!float.IsFinite(y) || !float.IsFinite(speed))
            {
                // An overflow (a huge jump): start again from the sample rather than carry infinity.
                s.value = x;
                s.speed = 0f;
                return x;
            }
            s.value = y;
            s.speed = speed;
            return y;
        }
    }
}
