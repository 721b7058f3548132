using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class RemotePlayerReceiverTests
    {
        const double Rate = 60.0;
        const double Latency = 0.02;
        const double Delay = 0.05;

        /// <summary>A player walking at 0.5 m/s and turning: linear in position, so interpolation is exact.</summary>
        static DeviceReading[] At(double t)
        {
            var head = new Vec3((float)(0.5 * t), 1.7f, 0.2f);
            return new[]
            {
                NetworkTestData.Tracked(head, Quat.YawRotation((float)(0.5 * t))),
                NetworkTestData.Tracked(head + new Vec3(-0.3f, -0.4f, 0.3f), Quat.YawRotation((float)(-0.3 * t))),
                NetworkTestData.Tracked(head + new Vec3(0.3f, -0.4f, (float)(0.3 + 0.1 * t)), Quat.YawRotation((float)(0.2 * t))),
            };
        }

        static RemotePlayerReceiverSettings Fixed()
        {
            RemotePlayerReceiverSettings s = RemotePlayerReceiverSettings.Default;
            s.adaptiveDelay = false;
            s.playbackDelay = Delay;
            return s;
        }

        /// <summary>The frame messages of <paramref name="count"/> frames from t = 10 s at 60 Hz.</summary>
        static List<byte[]> Stream(int count, double start = 10.0)
        {
            var sender = RemotePlayerSender.Create();
            var list = new List<byte[]>();
            for (int i = 0; i < count; i++)
            {
                var m = new byte[PlayerMessage.FrameSize];
                Assert.AreEqual(PlayerMessage.FrameSize, sender.WriteFrame(start + i / Rate, At(start + i / Rate), m));
                list.Add(m);
            }
            return list;
        }

        static double SendTime(int i, double start = 10.0) => start + i / Rate;

        static DeviceReading[] ReadAt(RemotePlayerReceiver r, double local)
        {
            var readings = new DeviceReading[3];
            r.Read(local, readings);
            return readings;
        }

        static void AssertPlays(DeviceReading[] got, double senderTime, double tolerance, string what, float angleTolerance = SmallestThree.MaxAngleError * 1.5f)
        {
            DeviceReading[] want = At(senderTime);
            for (int d = 0; d < 3; d++)
            {
                Assert.IsTrue(got[d].connected && got[d].isTracked, $"{what}: device {d} tracked");
                Assert.That(Vec3.Distance(got[d].position, want[d].position), Is.LessThanOrEqualTo(tolerance), $"{what}: device {d} position");
                Assert.That(Quat.Angle(got[d].rotation, want[d].rotation), Is.LessThanOrEqualTo(angleTolerance), $"{what}: device {d} rotation");
            }
        }

        [Test]
        public void AnInOrderStreamPlaysDelayedAndInterpolated()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(120);
            int next = 0;
            // Local clock = sender's clock + 1000 s: the receiver must learn the offset.
            for (double local = 1010.0; local < 1011.9; local += 1 / 97.0)
            {
                while (next < stream.Count && 1000 + SendTime(next) + Latency <= local)
                {
                    Assert.IsTrue(r.Receive(stream[next], 1000 + SendTime(next) + Latency));
                    next++;
                }
                DeviceReading[] got = ReadAt(r, local);
                double p = local - 1000 - Latency - Delay;
                if (p < SendTime(0)) { Assert.IsFalse(got[0].connected, "nothing to play yet"); continue; }
                if (p > SendTime(stream.Count - 1)) break;
                AssertPlays(got, p, 2e-4, $"local {local:F3}");
                Assert.AreEqual(local, got[0].timestamp, "stamped with the local time");
                Assert.AreEqual(p, r.PlaybackTime, PlayerMessage.TimeStep, "within the time code's rounding");
            }
            Assert.AreEqual(Latency + Delay + 1000, r.PlaybackLag, 1e-3);
            Assert.AreEqual(next, r.Counters.acceptedFrames);
            Assert.AreEqual(0, r.Counters.Dropped);
            Assert.That(r.Counters.interpolatedReads, Is.GreaterThan(100));
            Assert.That(r.BufferedFrames, Is.LessThanOrEqualTo(RemotePlayerReceiverSettings.Capacity));
        }

        /// <summary>Plays a stream delivered in the given order and per-frame arrival times; returns every read.</summary>
        static List<DeviceReading[]> Play(RemotePlayerReceiver r, List<byte[]> stream, IList<int> order, Func<int, double> arrival)
        {
            var events = new List<KeyValuePair<double, int>>();
            foreach (int i in order) events.Add(new KeyValuePair<double, int>(arrival(i), i));
            events.Sort((a, b) => a.Key.CompareTo(b.Key));
            var reads = new List<DeviceReading[]>();
            int e = 0;
            for (double local = 10.0; local < 12.5; local += 1 / 90.0)
            {
                while (e < events.Count && events[e].Key <= local) { r.Receive(stream[events[e].Value], events[e].Key); e++; }
                reads.Add(ReadAt(r, local));
            }
            return reads;
        }

        static void AssertSameReads(List<DeviceReading[]> a, List<DeviceReading[]> b)
        {
            Assert.AreEqual(a.Count, b.Count);
            for (int i = 0; i < a.Count; i++)
                for (int d = 0; d < 3; d++)
                {
                    Assert.AreEqual(a[i][d].isTracked, b[i][d].isTracked, $"read {i} device {d}");
                    Assert.AreEqual(a[i][d].position, b[i][d].position, $"read {i} device {d}");
                    Assert.AreEqual(a[i][d].rotation, b[i][d].rotation, $"read {i} device {d}");
                }
        }

        static List<int> InOrder(int n)
        {
            var l = new List<int>();
            for (int i = 0; i < n; i++) l.Add(i);
            return l;
        }

        [Test]
        public void ReorderedFramesPlayAsIfInOrder()
        {
            List<byte[]> stream = Stream(120);
            // The first frame without delay (it sets the lowest delay, so both receivers have the same lag); the
            // rest arrive shuffled within 30 ms, each before the playback needs it (50 ms delay less a frame).
            var rng = new Random(1);
            var jitter = new double[120];
            for (int i = 1; i < 120; i++) jitter[i] = rng.NextDouble() * 0.03;
            var reference = Play(new RemotePlayerReceiver(Fixed()), stream, InOrder(120), i => SendTime(i) + Latency + (i == 0 ? 0 : 0.03));
            var shuffled = new RemotePlayerReceiver(Fixed());
            var reads = Play(shuffled, stream, InOrder(120), i => SendTime(i) + Latency + jitter[i]);
            // Same lowest delay (frame 0's), the same lag: identical reads once both play.
            AssertSameReads(reference.GetRange(20, 150), reads.GetRange(20, 150));
            Assert.AreEqual(0, shuffled.Counters.Dropped);
            Assert.AreEqual(120, shuffled.Counters.acceptedFrames);
        }

        [Test]
        public void DuplicatesAreDroppedAndChangeNothing()
        {
            List<byte[]> stream = Stream(120);
            var order = new List<int>();
            for (int i = 0; i < 120; i++) { order.Add(i); order.Add(i); }
            var twice = new RemotePlayerReceiver(Fixed());
            var reads = Play(twice, stream, order, i => SendTime(i) + Latency);
            AssertSameReads(Play(new RemotePlayerReceiver(Fixed()), stream, InOrder(120), i => SendTime(i) + Latency), reads);
            Assert.AreEqual(120, twice.Counters.duplicates);
            Assert.AreEqual(120, twice.Counters.acceptedFrames);
        }

        [Test]
        public void LostFramesAreInterpolatedOver()
        {
            List<byte[]> stream = Stream(120);
            var order = new List<int>();
            for (int i = 0; i < 120; i++) if (i % 3 != 1 && i % 7 != 3) order.Add(i);
            var r = new RemotePlayerReceiver(Fixed());
            var reads = Play(r, stream, order, i => SendTime(i) + Latency);
            int checkedReads = 0;
            for (int k = 0; k < reads.Count; k++)
            {
                double p = 10.0 + k / 90.0 - Latency - Delay;
                if (p < SendTime(0) || p > SendTime(118)) continue;
                AssertPlays(reads[k], p, 2e-4, $"read {k}");
                checkedReads++;
            }
            Assert.That(checkedReads, Is.GreaterThan(150));
            Assert.AreEqual(0, r.Counters.Dropped);
        }

        [Test]
        public void AGapIsExtrapolatedBrieflyThenUntracked()
        {
            RemotePlayerReceiverSettings s = Fixed();
            var r = new RemotePlayerReceiver(s);
            List<byte[]> stream = Stream(120);
            // Frames 30..89 (one second) never arrive.
            var order = new List<int>();
            for (int i = 0; i < 120; i++) if (i < 30 || i >= 90) order.Add(i);
            var reads = Play(r, stream, order, i => SendTime(i) + Latency);
            double lastBefore = SendTime(29);
            bool sawExtrapolated = false, sawLost = false, sawBack = false;
            for (int k = 0; k < reads.Count; k++)
            {
                double p = 10.0 + k / 90.0 - Latency - Delay;
                if (p < SendTime(0) || p > SendTime(119)) continue;
                DeviceReading[] got = reads[k];
                if (p > lastBefore && p <= lastBefore + s.maxExtrapolation)
                {
                    // Linear motion: the extrapolation is exact.
                    // Linear motion, but the velocity comes from quantised frames: 0.1 mm over a frame, times the
                    // frames extrapolated.
                    double frames = (p - lastBefore) * Rate;
                    AssertPlays(got, p, 2e-4 + 1e-4 * frames, $"extrapolated {p - lastBefore:F3} s",
                        SmallestThree.MaxAngleError * (float)(1.5 + 2 * frames));
                    sawExtrapolated = true;
                }
                else if (p > lastBefore + s.maxExtrapolation && p < SendTime(90))
                {
                    for (int d = 0; d < 3; d++)
                    {
                        Assert.IsTrue(got[d].connected, "still connected");
                        Assert.IsFalse(got[d].isTracked, $"device {d} untracked in the gap");
                    }
                    // Held where the extrapolation stopped.
                    Assert.AreEqual(At(lastBefore + s.maxExtrapolation)[0].position.x, got[0].position.x, 2e-4 + 1e-4 * s.maxExtrapolation * Rate);
                    sawLost = true;
                }
                else if (p >= SendTime(90))
                {
                    AssertPlays(got, p, 2e-4, "after the gap");
                    sawBack = true;
                }
            }
            Assert.IsTrue(sawExtrapolated && sawLost && sawBack);
            Assert.That(r.Counters.extrapolatedReads, Is.GreaterThan(5));
            Assert.That(r.Counters.gapReads, Is.GreaterThan(50));
        }

        [Test]
        public void ExtrapolationIsCappedInSpeedAndTurn()
        {
            var r = new RemotePlayerReceiver(Fixed());
            var sender = RemotePlayerSender.Create();
            var m = new byte[PlayerMessage.FrameSize];
            DeviceReading[] a = At(10.0), b = At(10.0 + 1 / Rate);
            // 2 m and 90 degrees in one frame: a glitch, not a motion.
            b[0].position = a[0].position + new Vec3(2f, 0f, 0f);
            b[0].rotation = a[0].rotation * Quat.YawRotation(1.5708f);
            sender.WriteFrame(10.0, a, m); r.Receive(m, 10.0 + Latency);
            sender.WriteFrame(10.0 + 1 / Rate, b, m); r.Receive(m, 10.0 + 1 / Rate + Latency);
            double local = 10.0 + 1 / Rate + Latency + Delay + 0.08; // 80 ms past the newest frame
            DeviceReading[] got = ReadAt(r, local);
            Assert.IsTrue(got[0].isTracked);
            float moved = Vec3.Distance(got[0].position, b[0].position);
            Assert.That(moved, Is.LessThanOrEqualTo(RemotePlayerReceiverSettings.MaxExtrapolationSpeed * 0.08f + 1e-3f));
            Assert.That(moved, Is.GreaterThan(0.5f), "it does extrapolate, at the capped speed");
            Assert.That(Quat.Angle(got[0].rotation, b[0].rotation), Is.LessThanOrEqualTo(1.01f));
            // Past the limit the pose no longer moves, and nothing is tracked.
            DeviceReading[] later = ReadAt(r, local + 0.5);
            DeviceReading[] laterStill = ReadAt(r, local + 1.0);
            Assert.AreEqual(later[0].position, laterStill[0].position);
            Assert.IsFalse(later[0].isTracked || later[1].isTracked || later[2].isTracked);
        }

        [Test]
        public void LateFramesAreCountedAndNotPlayed()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(60);
            for (int i = 0; i < 30; i++) r.Receive(stream[i], SendTime(i) + Latency);
            double local = SendTime(29) + Latency + Delay + 0.02;
            ReadAt(r, local);
            Assert.IsFalse(r.Receive(stream[5], local), "an old frame not buffered any more");
            Assert.AreEqual(1, r.Counters.late);
            Assert.IsFalse(r.Receive(stream[29], local), "the frame being played: a duplicate");
            Assert.AreEqual(1, r.Counters.duplicates);
            Assert.IsTrue(r.Receive(stream[40], local));
        }

        [Test]
        public void EveryBadMessageIsCountedNeverThrown()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(40);
            for (int i = 0; i < 20; i++) Assert.IsTrue(r.Receive(stream[i], SendTime(i) + Latency));
            double local = SendTime(20) + Latency;
            DeviceReading[] before = ReadAt(r, local);

            byte[] good = stream[20];
            Assert.IsFalse(r.Receive(new ReadOnlySpan<byte>(good, 0, 10), local));
            Assert.IsFalse(r.Receive(ReadOnlySpan<byte>.Empty, local));
            var longer = new byte[good.Length + 3]; good.CopyTo(longer, 0);
            Assert.IsFalse(r.Receive(longer, local));
            byte[] m = (byte[])good.Clone(); m[0] = 0x31;
            Assert.IsFalse(r.Receive(m, local));
            m = (byte[])good.Clone(); m[0] = 0x1F;
            Assert.IsFalse(r.Receive(m, local));
            m = (byte[])good.Clone(); m[20] ^= 4;
            Assert.IsFalse(r.Receive(m, local));
            m = (byte[])good.Clone(); m[7] |= 0x40; Reseal(m);
            Assert.IsFalse(r.Receive(m, local));
            Assert.IsFalse(r.Receive(good, double.NaN));

            var sender = RemotePlayerSender.Create();
            var far = new byte[PlayerMessage.FrameSize];
            sender.WriteFrame(SendTime(20) + 50.0, At(SendTime(20)), far);
            Assert.IsFalse(r.Receive(far, local), "50 s in the future");
            sender.WriteFrame(SendTime(20) - 50.0, At(SendTime(20)), far);
            Assert.IsFalse(r.Receive(far, local), "50 s in the past");

            RemotePlayerCounters c = r.Counters;
            Assert.AreEqual(2, c.truncated);
            Assert.AreEqual(1, c.oversized);
            Assert.AreEqual(1, c.wrongVersion);
            Assert.AreEqual(1, c.unknownKind);
            Assert.AreEqual(1, c.badChecksum);
            Assert.AreEqual(1, c.invalidValue);
            Assert.AreEqual(3, c.timeOutOfRange);
            Assert.AreEqual(10, c.Dropped);
            Assert.AreEqual(30, c.received);
            Assert.AreEqual(20, c.acceptedFrames);

            // The stream goes on as if nothing had come.
            Assert.IsTrue(r.Receive(good, local));
            DeviceReading[] after = ReadAt(r, local);
            Assert.AreEqual(before[0].position, after[0].position);
        }

        static void Reseal(byte[] m)
        {
            ushort crc = Crc16.Compute(new ReadOnlySpan<byte>(m, 0, m.Length - 2));
            m[m.Length - 2] = (byte)crc;
            m[m.Length - 1] = (byte)(crc >> 8);
        }

        [TestCase(+100.0)]
        [TestCase(-100.0)]
        [TestCase(+2000.0)]
        public void AConfirmedClockJumpReanchorsTheStream(double jump)
        {
            var r = new RemotePlayerReceiver(Fixed());
            var sender = RemotePlayerSender.Create();
            var m = new byte[PlayerMessage.FrameSize];
            double local = 0;
            for (int i = 0; i < 60; i++)
            {
                sender.WriteFrame(SendTime(i), At(SendTime(i)), m);
                local = SendTime(i) + Latency;
                Assert.IsTrue(r.Receive(m, local));
                ReadAt(r, local);
            }
            // The sender's clock jumps (paused app, restart); local time goes on at the same pace.
            for (int k = 0; k < RemotePlayerReceiverSettings.ClockJumpConfirmFrames; k++)
            {
                local += 1 / Rate;
                sender.WriteFrame(SendTime(60 + k) + jump, At(SendTime(60 + k)), m);
                bool taken = r.Receive(m, local);
                Assert.AreEqual(k == RemotePlayerReceiverSettings.ClockJumpConfirmFrames - 1, taken, $"frame {k} after the jump");
            }
            Assert.AreEqual(1, r.Counters.resyncs);
            Assert.AreEqual(RemotePlayerReceiverSettings.ClockJumpConfirmFrames - 1, r.Counters.timeOutOfRange);
            for (int k = 3; k < 30; k++)
            {
                local += 1 / Rate;
                sender.WriteFrame(SendTime(60 + k) + jump, At(SendTime(60 + k)), m);
                Assert.IsTrue(r.Receive(m, local), $"frame {k} after the jump");
            }
            DeviceReading[] got = ReadAt(r, local);
            AssertPlays(got, local - Latency - Delay, 2e-4, "after the re-anchoring");
        }

        [Test]
        public void AnUnconfirmedJumpIsDroppedAndTheStreamGoesOn()
        {
            var r = new RemotePlayerReceiver(Fixed());
            var sender = RemotePlayerSender.Create();
            var m = new byte[PlayerMessage.FrameSize];
            for (int i = 0; i < 100; i++)
            {
                // Every tenth frame a glitched clock reading.
                double stamp = i % 10 == 5 ? SendTime(i) + 30.0 : SendTime(i);
                sender.WriteFrame(stamp, At(SendTime(i)), m);
                r.Receive(m, SendTime(i) + Latency);
            }
            Assert.AreEqual(0, r.Counters.resyncs);
            Assert.AreEqual(10, r.Counters.timeOutOfRange);
            Assert.AreEqual(90, r.Counters.acceptedFrames);
        }

        [Test]
        public void TheBodyIsTakenByRevision()
        {
            var r = new RemotePlayerReceiver(Fixed());
            Assert.IsFalse(r.HasBody);
            Assert.AreEqual(BodyShape.Default.Height, r.Body.Height, 1e-6);
            var m = new byte[PlayerMessage.BodySize];
            BodyShape tall = BodyShape.Default.Scaled(1.15f), small = BodyShape.Default.Scaled(0.9f);
            PlayerMessage.WriteBody(tall, 250, m);
            Assert.IsTrue(r.Receive(m, 1.0));
            Assert.IsTrue(r.HasBody);
            Assert.AreEqual(tall.Height, r.Body.Height, 1e-3);
            PlayerMessage.WriteBody(small, 249, m);
            r.Receive(m, 1.1);
            Assert.AreEqual(tall.Height, r.Body.Height, 1e-3, "an older revision arriving late is ignored");
            PlayerMessage.WriteBody(small, 3, m);
            r.Receive(m, 1.2);
            Assert.AreEqual(small.Height, r.Body.Height, 1e-3, "revision 3 follows 250 across the wrap");
            Assert.AreEqual(2, r.Counters.bodyChanges);
            Assert.AreEqual(3, r.Counters.acceptedBodies);
            m[40] ^= 1;
            Assert.IsFalse(r.Receive(m, 1.3));
            Assert.AreEqual(1, r.Counters.badChecksum);
        }

        [Test]
        public void TheAdaptiveDelayFollowsTheJitter()
        {
            var r = new RemotePlayerReceiver(RemotePlayerReceiverSettings.Default);
            List<byte[]> stream = Stream(600);
            var rng = new Random(3);
            var jitter = new double[600];
            for (int i = 0; i < 600; i++) jitter[i] = rng.NextDouble() * 0.08;
            var events = new List<KeyValuePair<double, int>>();
            for (int i = 0; i < 600; i++) events.Add(new KeyValuePair<double, int>(SendTime(i) + Latency + jitter[i], i));
            events.Sort((a, b) => a.Key.CompareTo(b.Key));
            int e = 0;
            long lateAfterSettling = -1;
            double previousPlayback = double.NegativeInfinity;
            for (double local = 10.0; local < 20.0; local += 1 / 90.0)
            {
                while (e < events.Count && events[e].Key <= local) { r.Receive(stream[events[e].Value], events[e].Key); e++; }
                ReadAt(r, local);
                if (!double.IsNaN(r.PlaybackTime))
                {
                    Assert.That(r.PlaybackTime, Is.GreaterThanOrEqualTo(previousPlayback), "playback never goes back");
                    previousPlayback = r.PlaybackTime;
                }
                if (lateAfterSettling < 0 && local > 14.0) lateAfterSettling = r.Counters.late;
            }
            // The spread of 0..80 ms of jitter plus the 20 ms margin.
            Assert.That(r.PlaybackDelay, Is.InRange(0.08, 0.11));
            Assert.AreEqual(lateAfterSettling, r.Counters.late, "no late frame once the delay has settled");
        }

        [Test]
        public void PlaybackNeverGoesBackEvenWhenTheCallersClockDoes()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(60);
            for (int i = 0; i < 60; i++) r.Receive(stream[i], SendTime(i) + Latency);
            double local = SendTime(30) + Latency + Delay;
            DeviceReading[] first = ReadAt(r, local);
            double playback = r.PlaybackTime;
            DeviceReading[] back = ReadAt(r, local - 0.2);
            Assert.AreEqual(playback, r.PlaybackTime, "held, not rewound");
            Assert.AreEqual(first[0].position, back[0].position);
            ReadAt(r, local + 0.05);
            Assert.AreEqual(playback + 0.05, r.PlaybackTime, 1e-9, "and it goes on from where it was");
        }

        [Test]
        public void AFullBufferPushesOutTheOldest()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(100);
            for (int i = 0; i < 100; i++) r.Receive(stream[i], SendTime(i) + Latency);
            Assert.AreEqual(RemotePlayerReceiverSettings.Capacity, r.BufferedFrames);
            Assert.AreEqual(100 - RemotePlayerReceiverSettings.Capacity, r.Counters.overflow);
        }

        [Test]
        public void ReadingsFeedTheGathererAsADeviceSourceWould()
        {
            var r = new RemotePlayerReceiver(Fixed());
            List<byte[]> stream = Stream(60);
            var gatherer = DeviceGatherer.Create();
            var readings = new DeviceReading[3];
            var samples = new DevicePose[3];
            var fresh = new bool[3];
            int next = 0, fed = 0;
            double last = double.NegativeInfinity;
            for (double local = 10.0; local < 11.0; local += 1 / 72.0)
            {
                while (next < stream.Count && SendTime(next) + Latency <= local) r.Receive(stream[next++], local);
                r.Read(local, readings);
                gatherer.Gather(readings, samples, fresh);
                if (!fresh[0]) continue;
                Assert.IsTrue(fresh[1] && fresh[2]);
                Assert.That(samples[0].timestamp, Is.GreaterThan(last));
                last = samples[0].timestamp;
                fed++;
            }
            Assert.That(fed, Is.GreaterThan(50));
        }

        [Test]
        public void ReceivingAndReadingAllocateNothing()
        {
            var r = new RemotePlayerReceiver(RemotePlayerReceiverSettings.Default);
            var sender = RemotePlayerSender.Create();
            sender.SetBody(BodyShape.Default);
            var m = new byte[PlayerMessage.MaxSize];
            var readings = new DeviceReading[3];
            DeviceReading[] pose = At(0);
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                double t = i / Rate;
                int n = sender.WriteFrame(t, pose, m);
                r.Receive(new ReadOnlySpan<byte>(m, 0, n), t + Latency);
                if (i % 60 == 0) { n = sender.WriteBody(t, m); r.Receive(new ReadOnlySpan<byte>(m, 0, n), t + Latency); }
                r.Receive(new ReadOnlySpan<byte>(m, 0, 5), t + Latency);
                r.Read(t + Latency, readings);
            }, "RemotePlayerReceiver.Receive + Read");
        }
    }
}
