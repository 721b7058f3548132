using System;
using System.Runtime.InteropServices;

namespace EgoMDM.Core
{
    /// <summary>
    /// Synthetic controller-position masking of the seed's section 1, exactly as signals.md specifies so that the
    /// trainer (Training~/egomdm_train/masking.py) draws the same masks from the same seed. Masks hold the
    /// condition's m: 1 = tracked, 0 = masked.
    /// </summary>
    internal static class MaskGenerator
    {
        /// <summary>Training window length; longer sequences are masked window after window.</summary>
        public const int WindowLength = 120;
        public const double BothProbability = 0.1;
        /// <summary>Cumulative threshold: u below it (and not below <see cref="BothProbability"/>) masks nothing.</summary>
        public const double NoneThreshold = 0.7;
        public const double SegmentMean = 30.0;
        public const double SegmentStdDev = 10.0;

        /// <summary>
        /// Draws one window of <paramref name="frames"/> frames from <paramref name="rng"/> (continuing it).
        /// A non-positive frame count draws nothing and returns an unmasked empty window.
        /// </summary>
        public static MaskWindow Draw(ref Pcg32 rng, int frames)
        {
            var w = new MaskWindow { mode = MaskMode.None, frames = frames < 0 ? 0 : frames };
            if (frames <= 0) return w;
            double u = rng.NextDouble();
            if (u < BothProbability) { w.mode = MaskMode.Both; return w; }
            if (u < NoneThreshold) return w;
            w.mode = MaskMode.Segments;
            DrawSegment(ref rng, frames, out w.leftStart, out w.leftLength);
            DrawSegment(ref rng, frames, out w.rightStart, out w.rightLength);
            return w;
        }

        static void DrawSegment(ref Pcg32 rng, int frames, out int start, out int length)
        {
            // Round as floor(x + 0.5): the one rounding rule both languages share exactly.
            double len = System.Math.Floor(SegmentMean + SegmentStdDev * rng.NextGaussian() + 0.5);
            if (len < 1.0) len = 1.0;
            if (len > frames) len = frames;
            length = (int)len;
            start = (int)System.Math.Floor(rng.NextDouble() * (frames - length + 1));
        }

        /// <summary>Writes a drawn window's masks (1 tracked, 0 masked) into the first <c>window.frames</c> entries.</summary>
        public static void Fill(in MaskWindow window, Span<byte> left, Span<byte> right)
        {
            int n = window.frames;
            if (left.Length < n || right.Length < n) n = System.Math.Min(left.Length, right.Length);
            for (int i = 0; i < n; i++)
            {
                left[i] = window.IsTracked(0, i) ? (byte)1 : (byte)0;
                right[i] = window.IsTracked(1, i) ? (byte)1 : (byte)0;
            }
        }

        /// <summary><see cref="Fill(in MaskWindow, Span{byte}, Span{byte})"/> as booleans (true = tracked).</summary>
        // A bool is one byte, 1 true and 0 false, so the byte version writes valid booleans through a cast.
        public static void Fill(in MaskWindow window, Span<bool> left, Span<bool> right) =>
            Fill(window, MemoryMarshal.Cast<bool, byte>(left), MemoryMarshal.Cast<bool, byte>(right));

        /// <summary>Draws and fills one window of <c>min(left.Length, right.Length)</c> frames.</summary>
        public static MaskWindow DrawWindow(ref Pcg32 rng, Span<byte> left, Span<byte> right)
        {
            MaskWindow w = Draw(ref rng, System.Math.Min(left.Length, right.Length));
            Fill(w, left, right);
            return w;
        }

        /// <summary>
        /// Masks a whole sequence of <c>min(left.Length, right.Length)</c> frames in consecutive windows of
        /// <see cref="WindowLength"/> (the last one shorter), all drawn from one continuing stream.
        /// Returns the number of windows.
        /// </summary>
        public static int DrawSequence(ref Pcg32 rng, Span<byte> left, Span<byte> right)
        {
            int total = System.Math.Min(left.Length, right.Length);
            int windows = 0;
            for (int start = 0; start < total; start += WindowLength)
            {
                int n = System.Math.Min(WindowLength, total - start);
                MaskWindow w = Draw(ref rng, n);
                Fill(w, left.Slice(start, n), right.Slice(start, n));
                windows++;
            }
            return windows;
        }

        /// <summary>Boolean version of <see cref="DrawSequence(ref Pcg32, Span{byte}, Span{byte})"/> (true = tracked).</summary>
        public static int DrawSequence(ref Pcg32 rng, Span<bool> left, Span<bool> right) =>
            DrawSequence(ref rng, MemoryMarshal.Cast<bool, byte>(left), MemoryMarshal.Cast<bool, byte>(right));
    }
}
