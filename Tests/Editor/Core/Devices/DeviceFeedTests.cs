using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// The device half of a frame as the Unity component runs it: gathered, then the grip offset applied once to
    /// the controllers only, then fed. The expected samples come from a separate gatherer and
    /// <see cref="GripToWrist.Apply"/> on the same readings.
    /// </summary>
    public class DeviceFeedTests
    {
        static DeviceReading Reading(Vec3 p, Quat q, double t) => new DeviceReading
        {
            connected = true,
            isTracked = true,
            trackingState = DeviceTrackingFlags.PositionAndRotation,
            position = p,
            rotation = q,
            timestamp = t,
        };

        static DeviceReading[] Frame(Random rng, double t) => new[]
        {
            Reading(new Vec3(0.1f, 1.6f, 0.2f), MathTestUtil.RandomQuat(rng), t),
            Reading(new Vec3(-0.3f, 1.0f, 0.3f), MathTestUtil.RandomQuat(rng), t + 0.001),
            Reading(new Vec3(0.3f, 1.0f, 0.3f), MathTestUtil.RandomQuat(rng), t + 0.002),
        };

        static BodyTracker Tracker()
        {
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = 1;
            return new BodyTracker(new CountingEncoder(), new OracleDenoiser { RecordSteps = false }, MotionModelInfo.Identity(125), settings);
        }

        [Test]
        public void TheGripOffsetIsAppliedOnceToTheControllersOnlyAndEverySampleIsFedOnce()
        {
            var rng = new Random(21);
            GripToWrist grip = GripToWrist.Mirrored(new Vec3(0.01f, -0.02f, 0.03f), MathTestUtil.RandomQuat(rng));
            DeviceFeed feed = DeviceFeed.Create(grip);
            DeviceGatherer reference = DeviceGatherer.Create();
            BodyTracker tracker = Tracker();
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            var expected = new DevicePose[3];
            var expectedFresh = new bool[3];
            for (int frame = 0; frame < 30; frame++)
            {
                DeviceReading[] readings = Frame(rng, 1.0 + frame / 72.0);
                Assert.AreEqual(3, feed.Feed(readings, samples, fresh, tracker), "frame " + frame);
                reference.Gather(readings, expected, expectedFresh);
                Assert.AreEqual(expected[0], samples[0], "the head as gathered, untouched");
                for (int d = 1; d < 3; d++)
                {
                    Assert.IsTrue(fresh[d]);
                    DevicePose wrist = grip.Apply((Device)d, expected[d]);
                    Assert.AreEqual(wrist.position, samples[d].position, "device " + d);
                    Assert.AreEqual(wrist.rotation, samples[d].rotation, "device " + d);
                    Assert.AreEqual(expected[d].timestamp, samples[d].timestamp);
                }
                // The same readings again (a source read twice in a frame): nothing new, nothing fed.
                Assert.AreEqual(0, feed.Feed(readings, samples, fresh, tracker));
                Assert.IsFalse(fresh[0] || fresh[1] || fresh[2]);
            }
            Assert.AreEqual(90, tracker.Counters.acceptedSamples, "every sample reached the tracker once");
        }

        [Test]
        public void AFeedAllocatesNothing()
        {
            var rng = new Random(22);
            DeviceFeed feed = DeviceFeed.Create(GripToWrist.For(ControllerProfile.Generic));
            BodyTracker tracker = Tracker();
            DeviceReading[] readings = Frame(rng, 1.0);
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            AllocationMeter.AssertNoAllocation(500, i =>
            {
                for (int d = 0; d < 3; d++) readings[d].timestamp = 1.0 + i / 72.0 + d * 0.001;
                feed.Feed(readings, samples, fresh, tracker);
            }, "DeviceFeed.Feed");
        }
    }
}
