using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Turns irregular device samples (any rate, any arrival order) into poses at the model's tick times
    /// (signals.md, "The model's tick"). Each device keeps a fixed-capacity history sorted by timestamp, so adding
    /// and sampling allocate nothing after construction.
    /// <para>Fallbacks: a sample with a non-finite timestamp is ignored; a non-finite position is stored as
    /// untracked at the origin; a non-finite or zero rotation becomes identity; a sample older than a full
    /// history is dropped; a sample with an existing timestamp replaces the stored one. A device with no sample
    /// yet reports untracked, identity rotation, origin. A tick before the oldest stored sample holds it.</para>
    /// </summary>
    public sealed class DeviceResampler
    {
        public const int DefaultCapacity = 64;

        readonly DevicePose[] _samples;   // DeviceCount rings of _capacity, each sorted oldest to newest
        readonly int[] _start = new int[DevicePose.DeviceCount];
        readonly int[] _count = new int[DevicePose.DeviceCount];
        readonly int _capacity;

        public DeviceResampler(int capacityPerDevice = DefaultCapacity)
        {
            _capacity = capacityPerDevice < 2 ? 2 : capacityPerDevice;
            _samples = new DevicePose[_capacity * DevicePose.DeviceCount];
        }

        public int Capacity => _capacity;

        public int Count(Device device) => _count[Index(device)];

        /// <summary>Forgets every sample (a teleport or a new session).</summary>
        public void Clear()
        {
            for (int d = 0; d < DevicePose.DeviceCount; d++) { _start[d] = 0; _count[d] = 0; }
        }

        /// <summary>Newest stored sample's timestamp, or negative infinity if the device has none.</summary>
        public double NewestTime(Device device)
        {
            int d = Index(device);
            return _count[d] == 0 ? double.NegativeInfinity : At(d, _count[d] - 1).timestamp;
        }

        public void Add(Device device, in DevicePose sample)
        {
            if (double.IsNaN(sample.timestamp) || double.IsInfinity(sample.timestamp)) return;
            DevicePose s = sample;
            if (!s.position.IsFinite) { s.position = Vec3.Zero; s.isTracked = false; }
            s.rotation = Quat.NormalizeSafe(s.rotation);

            int d = Index(device);
            int n = _count[d];
            // Position after the last sample not newer than s: arrivals are nearly ordered, so scan from the end.
            int pos = n;
            while (pos > 0 && At(d, pos - 1).timestamp > s.timestamp) pos--;
            if (pos > 0 && At(d, pos - 1).timestamp == s.timestamp) { At(d, pos - 1) = s; return; }
            if (n == _capacity)
            {
                if (pos == 0) return; // older than the whole history
                _start[d] = (_start[d] + 1) % _capacity;
                n--;
                pos--;
            }
            for (int i = n; i > pos; i--) At(d, i) = At(d, i - 1);
            At(d, pos) = s;
            _count[d] = n + 1;
        }

        /// <summary>The device's pose at <paramref name="tickTime"/>, stamped with it.</summary>
        public DevicePose Sample(Device device, double tickTime)
        {
            int d = Index(device);
            int n = _count[d];
            if (n == 0) return DevicePose.Missing(tickTime);
            // Last sample at or before the tick.
            int i = n - 1;
            while (i >= 0 && At(d, i).timestamp > tickTime) i--;
            if (i < 0) return DevicePoseInterpolation.Hold(At(d, 0), tickTime);
            ref DevicePose before = ref At(d, i);
            if (i == n - 1 || before.timestamp == tickTime) return DevicePoseInterpolation.Hold(before, tickTime);
            return DevicePoseInterpolation.Between(before, At(d, i + 1), tickTime);
        }

        /// <summary>All three devices at one tick.</summary>
        public void SampleAll(double tickTime, out DevicePose head, out DevicePose left, out DevicePose right)
        {
            head = Sample(Device.Head, tickTime);
            left = Sample(Device.LeftController, tickTime);
            right = Sample(Device.RightController, tickTime);
        }

        static int Index(Device device)
        {
            int d = (int)device;
            return d < 0 ? 0 : d >= DevicePose.DeviceCount ? DevicePose.DeviceCount - 1 : d;
        }

        ref DevicePose At(int device, int logical) =>
            ref _samples[device * _capacity + (_start[device] + logical) % _capacity];
    }
}
