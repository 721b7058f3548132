using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One frame of device input on its way to a <see cref="BodyTracker"/>, the same for every host (the Unity
    /// component, a replay, a test): the raw readings through the gathering rules (<see cref="DeviceGatherer"/>),
    /// each new controller sample from its grip pose to the model's controller frame (<see cref="GripToWrist"/>:
    /// once, controllers only; the head as it came), and every new sample added to the tracker. Allocation-free,
    /// exception-free.
    /// </summary>
    public struct DeviceFeed
    {
        public DeviceGatherer gatherer;
        public GripToWrist gripToWrist;

        /// <summary>A feed that has seen nothing, with the controllers' offsets <paramref name="grip"/>.</summary>
        public static DeviceFeed Create(in GripToWrist grip) => new DeviceFeed { gatherer = DeviceGatherer.Create(), gripToWrist = grip };

        /// <summary>
        /// Gathers this frame's <paramref name="readings"/> (Device order). For each device with a new sample,
        /// <c>fresh[d]</c> is true and <c>samples[d]</c> is that sample in the model's convention (what the tracker
        /// was given); <c>fresh[d] = false</c> leaves <c>samples[d]</c> as it was. The new samples go to
        /// <paramref name="tracker"/> when it is not null. Returns how many samples were new.
        /// </summary>
        public int Feed(ReadOnlySpan<DeviceReading> readings, Span<DevicePose> samples, Span<bool> fresh, BodyTracker tracker)
        {
            gatherer.Gather(readings, samples, fresh);
            int n = Math.Min(Math.Min(samples.Length, fresh.Length), DevicePose.DeviceCount);
            int count = 0;
            for (int d = 0; d < n; d++)
            {
                if (!fresh[d]) continue;
                var device = (Device)d;
                if (device != Device.Head) samples[d] = gripToWrist.Apply(device, samples[d]);
                tracker?.AddSample(device, samples[d]);
                count++;
            }
            return count;
        }
    }
}
