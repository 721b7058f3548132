using System;
using EgoMDM.Core;

namespace EgoMDM
{
    /// <summary>
    /// A device source that passes another's readings through unchanged and hands each frame's readings to a
    /// listener (the recorder) on the way: the body sees exactly what it would without it, and the recording holds
    /// exactly what the body was given. A failing inner source throws as before and nothing is handed on.
    /// </summary>
    public sealed class RecordingDeviceSource : IDeviceSource
    {
        /// <summary>Called with each frame's readings after the inner source filled them.</summary>
        public delegate void ReadingsHandler(ReadOnlySpan<DeviceReading> readings);

        public RecordingDeviceSource(IDeviceSource inner)
        {
            Inner = inner ?? throw new ArgumentNullException(nameof(inner));
        }

        public IDeviceSource Inner { get; }

        /// <summary>The listener, or null (then this is a plain pass-through).</summary>
        public ReadingsHandler Listener { get; set; }

        /// <summary>Frames read so far (the recorder checks that the body reads through it).</summary>
        public long ReadCount { get; private set; }

        readonly DeviceReading[] m_Last = new DeviceReading[DevicePose.DeviceCount];

        /// <summary>The last frame's readings (head, left, right; disconnected before the first), for gizmos.</summary>
        public ReadOnlySpan<DeviceReading> LastReadings => m_Last;

        public void Read(Span<DeviceReading> readings)
        {
            Inner.Read(readings);
            ReadCount++;
            for (int d = 0; d < m_Last.Length && d < readings.Length; d++) m_Last[d] = readings[d];
            Listener?.Invoke(readings);
        }
    }
}
