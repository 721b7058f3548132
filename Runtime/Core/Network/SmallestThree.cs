using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// A unit quaternion in 32 bits (network-format.md, "Rotations"): the index of its largest component (2 bits)
    /// and the other three, each in [-1/sqrt 2, 1/sqrt 2], at <see cref="Bits"/> bits (1023 codes, 0 exact); the largest is rebuilt as
    /// the positive root (q and -q are the same rotation). Error bound: <see cref="MaxAngleError"/>.
    /// </summary>
    public static class SmallestThree
    {
        public const int Bits = 10;
        // Codes 0..Max - 1 with the middle one for 0 (identity exactly); code Max is never written.
        const uint Max = (1u << Bits) - 1;
        const uint Mid = (Max - 1) / 2;
        const float Range = 0.70710678f;
        /// <summary>Quantisation step of a component.</summary>
        public const float Step = Range / Mid;
        /// <summary>
        /// Largest angle (rad) between a unit rotation and its decoded value: with per-component error
        /// <c>h = Step / 2</c>, the three sent components are off by at most <c>sqrt(3) h</c>, the rebuilt largest
        /// one (at least 1/2) by at most <c>sqrt(3)</c> times that, so <c>|q - q'| &lt;= 2 sqrt(3) h</c> and the angle
        /// <c>4 asin(|q - q'| / 2)</c>; rounded up with room for float arithmetic.
        /// </summary>
        public const float MaxAngleError = 4.9e-3f;

        /// <summary>Packs a rotation; a non-finite or zero-length one packs as identity.</summary>
        public static uint Pack(Quat q)
        {
            if (!q.IsFinite || !(q.LengthSquared > 1e-12f)) q = Quat.Identity;
            q = Quat.NormalizeSafe(q);
            int largest = 0;
            float best = MathF.Abs(q.x);
            if (MathF.Abs(q.y) > best) { largest = 1; best = MathF.Abs(q.y); }
            if (MathF.Abs(q.z) > best) { largest = 2; best = MathF.Abs(q.z); }
            if (MathF.Abs(q.w) > best) { largest = 3; }
            float sign = Component(q, largest) < 0f ? -1f : 1f;
            uint packed = (uint)largest << (3 * Bits);
            int shift = 2 * Bits;
            for (int i = 0; i < 4; i++)
            {
                if (i == largest) continue;
                float c = sign * Component(q, i);
                float u = c / Step + Mid;
                uint code = u <= 0f ? 0u : u >= Max - 1 ? Max - 1 : (uint)(u + 0.5f);
                packed |= code << shift;
                shift -= Bits;
            }
            return packed;
        }

        /// <summary>Unpacks a rotation; false (and identity) when the bits are no unit quaternion's smallest three
        /// (the sent components outweigh the rebuilt largest one beyond the quantisation's slack).</summary>
        public static bool TryUnpack(uint packed, out Quat q)
        {
            int largest = (int)(packed >> (3 * Bits)) & 3;
            // Four locals rather than a stackalloc'd span: Burst-friendly and allocation-free everywhere.
            float c0 = 0f, c1 = 0f, c2 = 0f, c3 = 0f;
            float sum = 0f, biggest = 0f;
            bool invalid = false;
            int shift = 2 * Bits;
            for (int i = 0; i < 4; i++)
            {
                if (i == largest) continue;
                uint code = (packed >> shift) & Max;
                if (code == Max) invalid = true;
                float v = ((int)code - (int)Mid) * Step;
                if (i == 0) c0 = v; else if (i == 1) c1 = v; else if (i == 2) c2 = v; else c3 = v;
                sum += v * v;
                biggest = MathF.Max(biggest, MathF.Abs(v));
                shift -= Bits;
            }
            // The largest of four unit components is at least 1/2, so the others' squares sum to at most 3/4.
            const float Slack = 2.5f * Step;
            float w = MathF.Sqrt(MathF.Max(0f, 1f - sum));
            if (invalid || sum > 0.75f + Slack || biggest > w + Slack)
            {
                q = Quat.Identity;
                return false;
            }
            if (largest == 0) c0 = w; else if (largest == 1) c1 = w; else if (largest == 2) c2 = w; else c3 = w;
            q = Quat.NormalizeSafe(new Quat(c0, c1, c2, c3));
            return true;
        }

        static float Component(in Quat q, int i) => i == 0 ? q.x : i == 1 ? q.y : i == 2 ? q.z : q.w;
    }
}
