using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Turns irregular device samples (any rate, any arrival order) into poses at the model's tick times
    /// (signals.md, "The model's tick") for the three devices: a <see cref="DeviceSampleRing"/> per device over
    /// storage allocated once here, so adding and sampling allocate nothing. Fallbacks as in
    /// <see cref="DeviceSampleRing"/>. Burst code can use <see cref="DeviceSampleRing"/> directly on its own storage.
    /// </summary>
    internal sealed class DeviceResampler
    {
        public const int DefaultCapacity = 64;

        readonly DevicePose[] _storage;
        readonly DeviceSampleRing[] _rings = new DeviceSampleRing[DevicePose.DeviceCount];
        readonly int _capacity;

        public DeviceResampler(int capacityPerDevice = DefaultCapacity)
        {
            _capacity = capacityPerDevice < 2 ? 2 : capacityPerDevice;
            _storage = new DevicePose[_capacity * DevicePose.DeviceCount];
        }

        public int Capacity => _capacity;

        public int Count(Device device) => _rings[Index(device)].count;

        /// <summary>Forgets every sample (a teleport or a new session).</summary>
        public void Clear()
        {
            for (int d = 0; d < _rings.Length; d++) _rings[d].Clear();
        }

        /// <summary>Newest stored sample's timestamp, or negative infinity if the device has none.</summary>
        public double NewestTime(Device device)
        {
            int d = Index(device);
            return DeviceSampleRing.NewestTime(_rings[d], Storage(d));
        }

        public void Add(Device device, in DevicePose sample)
        {
            int d = Index(device);
            DeviceSampleRing.Add(ref _rings[d], Storage(d), sample);
        }

        /// <summary>The device's pose at <paramref name="tickTime"/>, stamped with it.</summary>
        public DevicePose Sample(Device device, double tickTime)
        {
            int d = Index(device);
            return DeviceSampleRing.Sample(_rings[d], Storage(d), tickTime);
        }

        /// <summary>All three devices at one tick.</summary>
        public void SampleAll(double tickTime, out DevicePose head, out DevicePose left, out DevicePose right)
        {
            head = Sample(Device.Head, tickTime);
            left = Sample(Device.LeftController, tickTime);
            right = Sample(Device.RightController, tickTime);
        }

        Span<DevicePose> Storage(int device) => new Span<DevicePose>(_storage, device * _capacity, _capacity);

        static int Index(Device device)
        {
            int d = (int)device;
            return d < 0 ? 0 : d >= DevicePose.DeviceCount ? DevicePose.DeviceCount - 1 : d;
        }
    }
}
