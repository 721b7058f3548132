using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One device's recent samples, sorted by timestamp, in caller-owned storage (an array, a stackalloc or a
    /// NativeArray): a blittable cursor plus static methods, so the Burst-compiled path can resample without a
    /// managed object. <see cref="DeviceResampler"/> wraps three of them for ordinary C#.
    /// <para>Rules (signals.md, "The model's tick"): a sample with a non-finite timestamp is ignored; a non-finite
    /// position is stored as untracked at the origin; a non-finite or zero rotation becomes identity; a sample with
    /// an existing timestamp replaces the stored one; when full, the oldest is dropped, or the new sample if it is
    /// older than all. Sampling with no sample gives untracked identity at the origin; a tick before the oldest
    /// sample or after the newest holds it; in between, the bracketing pair is interpolated.</para>
    /// </summary>
    [Serializable]
    internal struct DeviceSampleRing
    {
        public int start;
        public int count;

        public void Clear() { start = 0; count = 0; }

        public static void Add(ref DeviceSampleRing ring, Span<DevicePose> storage, in DevicePose sample)
        {
            int capacity = storage.Length;
            if (capacity == 0 || double.IsNaN(sample.timestamp) || double.IsInfinity(sample.timestamp)) return;
            DevicePose s = sample;
            if (!s.position.IsFinite) { s.position = Vec3.Zero; s.isTracked = false; }
            s.rotation = Quat.NormalizeSafe(s.rotation);

            int n = ring.count;
            // Arrivals are nearly ordered, so the insertion point is found from the newest end.
            int pos = n;
            while (pos > 0 && At(ring, storage, pos - 1).timestamp > s.timestamp) pos--;
            if (pos > 0 && At(ring, storage, pos - 1).timestamp == s.timestamp) { At(ring, storage, pos - 1) = s; return; }
            if (n == capacity)
            {
                if (pos == 0) return;
                ring.start = (ring.start + 1) % capacity;
                n--;
                pos--;
            }
            for (int i = n; i > pos; i--) At(ring, storage, i) = At(ring, storage, i - 1);
            At(ring, storage, pos) = s;
            ring.count = n + 1;
        }

        /// <summary>The pose at <paramref name="tickTime"/>, stamped with it.</summary>
        public static DevicePose Sample(in DeviceSampleRing ring, ReadOnlySpan<DevicePose> storage, double tickTime)
        {
            int n = ring.count;
            if (n == 0 || storage.Length == 0) return DevicePose.Missing(tickTime);
            int i = n - 1;
            while (i >= 0 && At(ring, storage, i).timestamp > tickTime) i--;
            if (i < 0) return DevicePoseInterpolation.Hold(At(ring, storage, 0), tickTime);
            DevicePose before = At(ring, storage, i);
            if (i == n - 1 || before.timestamp == tickTime) return DevicePoseInterpolation.Hold(before, tickTime);
            return DevicePoseInterpolation.Between(before, At(ring, storage, i + 1), tickTime);
        }

        /// <summary>Timestamp of the newest sample, or negative infinity when empty.</summary>
        public static double NewestTime(in DeviceSampleRing ring, ReadOnlySpan<DevicePose> storage) =>
            ring.count == 0 ? double.NegativeInfinity : At(ring, storage, ring.count - 1).timestamp;

        static ref DevicePose At(in DeviceSampleRing ring, Span<DevicePose> storage, int logical) =>
            ref storage[(ring.start + logical) % storage.Length];

        static DevicePose At(in DeviceSampleRing ring, ReadOnlySpan<DevicePose> storage, int logical) =>
            storage[(ring.start + logical) % storage.Length];
    }
}
