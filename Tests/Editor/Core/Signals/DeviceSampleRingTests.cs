using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class DeviceSampleRingTests
    {
        [Test]
        public void WorksOnStackStorageAndWrapsAround()
        {
            Span<DevicePose> storage = stackalloc DevicePose[3];
            var ring = new DeviceSampleRing();
            // Times 0..5 arrive as 1, 0, 3, 2, 5, 4; only the newest three survive, sorted.
            int[] order = { 1, 0, 3, 2, 5, 4 };
            foreach (int i in order)
                DeviceSampleRing.Add(ref ring, storage, new DevicePose(new Vec3(i, 0, 0), Quat.Identity, true, i));
            Assert.That(ring.count, Is.EqualTo(3));
            Assert.That(DeviceSampleRing.NewestTime(ring, storage), Is.EqualTo(5.0));
            Assert.That(DeviceSampleRing.Sample(ring, storage, 3.25).position.x, Is.EqualTo(3.25f).Within(1e-6f));
            Assert.That(DeviceSampleRing.Sample(ring, storage, 4.5).position.x, Is.EqualTo(4.5f).Within(1e-6f));
            Assert.That(DeviceSampleRing.Sample(ring, storage, 1.0).position.x, Is.EqualTo(3f), "before the oldest kept: hold it");
            // Same timestamp replaces.
            DeviceSampleRing.Add(ref ring, storage, new DevicePose(new Vec3(40, 0, 0), Quat.Identity, false, 4));
            Assert.That(ring.count, Is.EqualTo(3));
            DevicePose p = DeviceSampleRing.Sample(ring, storage, 4.0);
            Assert.That(p.position.x, Is.EqualTo(40f));
            Assert.That(p.isTracked, Is.False);
        }

        [Test]
        public void EmptyStorageReportsAMissingDevice()
        {
            var ring = new DeviceSampleRing();
            DeviceSampleRing.Add(ref ring, Span<DevicePose>.Empty, new DevicePose(Vec3.UnitX, Quat.Identity, true, 0));
            DevicePose p = DeviceSampleRing.Sample(ring, ReadOnlySpan<DevicePose>.Empty, 0);
            Assert.That(p.isTracked, Is.False);
            Assert.That(p.rotation, Is.EqualTo(Quat.Identity));
        }
    }
}
