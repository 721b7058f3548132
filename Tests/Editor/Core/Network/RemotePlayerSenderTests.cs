using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class RemotePlayerSenderTests
    {
        [Test]
        public void ANewBodyGoesWithThreeFramesThenOnceAnInterval()
        {
            var sender = RemotePlayerSender.Create(bodyInterval: 0.5);
            var buffer = new byte[PlayerMessage.MaxSize];
            Assert.IsFalse(sender.BodyDue(0), "no body, nothing to send");
            Assert.AreEqual(0, sender.WriteBody(0, buffer));
            Assert.IsTrue(sender.SetBody(BodyShape.Default));
            var sentAt = new System.Collections.Generic.List<int>();
            for (int i = 0; i < 120; i++)
            {
                double t = i / 60.0;
                if (sender.BodyDue(t)) { Assert.AreEqual(PlayerMessage.BodySize, sender.WriteBody(t, buffer)); sentAt.Add(i); }
                sender.WriteFrame(t, new DeviceReading[3], buffer);
            }
            CollectionAssert.AreEqual(new[] { 0, 1, 2, 32, 62, 92 }, sentAt);
            Assert.AreEqual(120, sender.NextSequence);
            Assert.AreEqual(0, sender.BodyRevision);

            Assert.IsFalse(sender.SetBody(default), "an invalid body is not taken");
            Assert.IsTrue(sender.SetBody(BodyShape.Default.Scaled(1.1f)));
            Assert.AreEqual(1, sender.BodyRevision);
            Assert.IsTrue(sender.BodyDue(2.0), "a new body is due at once");
            sender.WriteBody(2.0, buffer);
            Assert.AreEqual(PlayerMessageError.None, PlayerMessage.TryReadBody(buffer.AsSpan(0, PlayerMessage.BodySize), out BodyShape shape, out byte revision));
            Assert.AreEqual(1, revision);
            Assert.AreEqual(BodyShape.Default.Scaled(1.1f).Height, shape.Height, 1e-3);
        }

        [Test]
        public void TooShortABufferWritesNothingAndKeepsTheSequence()
        {
            var sender = RemotePlayerSender.Create();
            Assert.AreEqual(0, sender.WriteFrame(0, new DeviceReading[3], new byte[10]));
            Assert.AreEqual(0, sender.NextSequence);
        }

        [Test]
        public void SessionFramesGroupSamplesByTimeAndHoldMissingDevices()
        {
            var session = new Session();
            Quat q = Quat.YawRotation(0.3f);
            session.samples = new[]
            {
                new DeviceSample(1, new DevicePose(new Vec3(1, 1, 1), q, true, 0.0)),
                new DeviceSample(0, new DevicePose(new Vec3(0, 1.7f, 0), q, true, 0.0)),
                new DeviceSample(0, new DevicePose(new Vec3(0, 1.7f, 0.1f), q, true, 1 / 60.0)),
                new DeviceSample(2, new DevicePose(new Vec3(2, 1, 1), q, false, 1 / 60.0)),
                new DeviceSample(0, new DevicePose(new Vec3(0, 1.7f, 0.2f), q, true, double.NaN)),
            };
            var frames = new SessionFrames(session);
            Assert.AreEqual(2, frames.Count, "two times; the NaN-dated sample is left out");
            ReadOnlySpan<DeviceReading> f0 = frames.Readings(0);
            Assert.IsTrue(f0[0].connected && f0[1].connected);
            Assert.IsFalse(f0[2].connected, "the right controller has not reported yet");
            ReadOnlySpan<DeviceReading> f1 = frames.Readings(1);
            Assert.AreEqual(0.1f, f1[0].position.z);
            Assert.AreEqual(new Vec3(1, 1, 1), f1[1].position, "the left controller holds its reading");
            Assert.IsTrue(f1[2].connected);
            Assert.IsFalse(f1[2].isTracked);
            Assert.AreEqual(DeviceTrackingFlags.Rotation, f1[2].trackingState, "untracked: rotation only");
            Assert.AreEqual(1, frames.FrameAt(0.02));
            Assert.AreEqual(-1, frames.FrameAt(-0.1));
            Assert.AreEqual(2 / 60.0, frames.Duration, 1e-12);
        }
    }
}
