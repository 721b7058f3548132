using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>Turns a stream of tracked flags per device into <see cref="TrackingLossMarker"/>s.</summary>
    public sealed class TrackingLossDetector
    {
        readonly List<TrackingLossMarker> _closed = new List<TrackingLossMarker>();
        readonly double[] _openSince = { double.NaN, double.NaN, double.NaN };

        /// <summary>One sample of the device: an untracked one opens a loss, the next tracked one closes it.</summary>
        public void Add(Device device, bool tracked, double timestamp)
        {
            int d = (int)device;
            if ((uint)d >= DevicePose.DeviceCount) return;
            bool open = !double.IsNaN(_openSince[d]);
            if (!tracked && !open) _openSince[d] = timestamp;
            else if (tracked && open)
            {
                _closed.Add(new TrackingLossMarker(device, _openSince[d], timestamp));
                _openSince[d] = double.NaN;
            }
        }

        /// <summary>Whether the device is lost now.</summary>
        public bool IsLost(Device device) => (uint)device < DevicePose.DeviceCount && !double.IsNaN(_openSince[(int)device]);

        /// <summary>Closed losses and the open ones (End NaN), sorted by start.</summary>
        public List<TrackingLossMarker> Markers()
        {
            var all = new List<TrackingLossMarker>(_closed);
            for (int d = 0; d < DevicePose.DeviceCount; d++)
                if (!double.IsNaN(_openSince[d])) all.Add(new TrackingLossMarker((Device)d, _openSince[d], double.NaN));
            all.Sort((a, b) => a.Start != b.Start ? a.Start.CompareTo(b.Start) : a.Device.CompareTo(b.Device));
            return all;
        }

        public void Clear()
        {
            _closed.Clear();
            for (int d = 0; d < _openSince.Length; d++) _openSince[d] = double.NaN;
        }
    }
}
