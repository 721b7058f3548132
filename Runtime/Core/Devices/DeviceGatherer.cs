// Placeholder (replaced by the core-unity engineer at merge): the signatures of core-unity's DeviceGatherer only,
// so EgoMDMBody compiles; this body passes connected readings through without the gathering rules.
using System;

namespace EgoMDM.Core
{
    [Serializable]
    public struct DeviceGatherer
    {
        public static DeviceGatherer Create() => default;

        public void Reset() => this = default;

        public void Gather(ReadOnlySpan<DeviceReading> readings, Span<DevicePose> samples, Span<bool> fresh)
        {
            int n = Math.Min(Math.Min(readings.Length, samples.Length), Math.Min(fresh.Length, DevicePose.DeviceCount));
            for (int d = 0; d < fresh.Length; d++) fresh[d] = false;
            for (int d = 0; d < n; d++)
            {
                if (!readings[d].connected) continue;
                samples[d] = new DevicePose(readings[d].position, readings[d].rotation, readings[d].isTracked, readings[d].timestamp);
                fresh[d] = true;
            }
        }
    }
}
