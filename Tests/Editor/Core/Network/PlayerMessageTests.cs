using System;
using EgoMDM.Core;
using NUnit.Framework;
using static EgoMDM.Tests.NetworkTestData;

namespace EgoMDM.Tests
{
    public class PlayerMessageTests
    {
        static byte[] Frame(DeviceReading[] readings, ushort sequence = 7, double time = 12.3456)
        {
            var bytes = new byte[PlayerMessage.FrameSize];
            Assert.AreEqual(PlayerMessage.FrameSize, PlayerMessage.WriteFrame(PlayerFrame.From(readings, sequence, time), bytes));
            return bytes;
        }

        static PlayerFrame Read(byte[] bytes)
        {
            Assert.AreEqual(PlayerMessageError.None, PlayerMessage.TryReadFrame(bytes, out PlayerFrame f));
            return f;
        }

        /// <summary>Recomputes the CRC after a deliberate edit, so that only the edited value can be refused.</summary>
        static void Reseal(byte[] m)
        {
            ushort crc = Crc16.Compute(new ReadOnlySpan<byte>(m, 0, m.Length - 2));
            m[m.Length - 2] = (byte)crc;
            m[m.Length - 1] = (byte)(crc >> 8);
        }

        [Test]
        public void Crc16MatchesTheCatalogueCheckValue()
        {
            // CRC-16/CCITT-FALSE of "123456789" is 0x29B1 (the CRC catalogue's check value).
            Assert.AreEqual(0x29B1, Crc16.Compute(System.Text.Encoding.ASCII.GetBytes("123456789")));
        }

        [Test]
        public void SizesStayWithinTheBudget()
        {
            // The budget of network-format.md: at most 44 bytes a frame, 2.64 KB/s of frames at 60 Hz, and with the
            // body repeated every second (the sender's default) at most 2.8 KB/s.
            Assert.That(PlayerMessage.FrameSize, Is.LessThanOrEqualTo(44));
            Assert.That(PlayerMessage.FrameSize * 60, Is.LessThanOrEqualTo(2640));
            var sender = RemotePlayerSender.Create();
            Assert.IsTrue(sender.SetBody(BodyShape.Default));
            var rng = new Random(1);
            var buffer = new byte[PlayerMessage.MaxSize];
            long bytes = 0;
            for (int i = 0; i < 600; i++)
            {
                double t = i / 60.0;
                if (sender.BodyDue(t)) bytes += sender.WriteBody(t, buffer);
                int n = sender.WriteFrame(t, Player(rng, new Vec3(0f, 1.7f, 0f)), buffer);
                Assert.AreEqual(PlayerMessage.FrameSize, n);
                bytes += n;
            }
            Assert.That(bytes / 10.0, Is.LessThanOrEqualTo(2800), "bytes per second over 10 s at 60 Hz");
            Assert.That(bytes / 10.0, Is.GreaterThan(PlayerMessage.FrameSize * 60), "the body was sent too");
        }

        [Test]
        public void PositionsRoundTripWithinHalfAStep()
        {
            // Brute force over random players in a 20 m room and near the head's range limit: every coordinate
            // within half the 0.1 mm step (plus the float's own rounding at that magnitude).
            var rng = new Random(2);
            double worst = 0, worstBudgetRatio = 0;
            for (int i = 0; i < 20000; i++)
            {
                Vec3 head = i % 10 == 0 ? RandomPosition(rng, PlayerMessage.MaxHeadCoordinate - 2) : RandomPosition(rng, 10);
                DeviceReading[] sent = Player(rng, head);
                PlayerFrame got = Read(Frame(sent));
                for (int d = 0; d < 3; d++)
                    for (int k = 0; k < 3; k++)
                    {
                        float want = sent[d].position[k];
                        double err = Math.Abs(got[d].position[k] - (double)want);
                        double budget = PlayerMessage.PositionStep / 2 + 2 * HalfUlp(want) + 1e-12;
                        worstBudgetRatio = Math.Max(worstBudgetRatio, err / budget);
                        if (Math.Abs(want) < 16) worst = Math.Max(worst, err);
                    }
            }
            Assert.That(worstBudgetRatio, Is.LessThanOrEqualTo(1.0));
            Assert.That(worst, Is.LessThanOrEqualTo(0.5e-4 + 1e-6), "within 16 m: half a step");
            Assert.That(worst, Is.GreaterThan(0.4e-4), "the brute force reached near the bound (it is tight)");
        }

        [Test]
        public void RotationsRoundTripWithinTheStatedAngle()
        {
            // Brute force: random rotations, plus the worst case of the bound's derivation (the largest component
            // near 1/2, the others equal) with small perturbations.
            var rng = new Random(3);
            float worst = 0f;
            for (int i = 0; i < 200000; i++)
            {
                Quat q = RandomRotation(rng);
                if (i % 4 == 0)
                {
                    float e = 0.01f;
                    q = Quat.NormalizeSafe(new Quat(0.5f + e * (float)rng.NextDouble(), 0.5f + e * (float)rng.NextDouble(),
                        0.5f + e * (float)rng.NextDouble(), 0.5f + e * (float)rng.NextDouble()));
                }
                Assert.IsTrue(SmallestThree.TryUnpack(SmallestThree.Pack(q), out Quat back));
                worst = Math.Max(worst, AngleBetween(q, back));
            }
            Assert.That(worst, Is.LessThanOrEqualTo(SmallestThree.MaxAngleError));
            Assert.That(worst, Is.GreaterThan(SmallestThree.MaxAngleError / 4), "10-bit quantisation shows");
            TestContext.WriteLine($"smallest three at {SmallestThree.Bits} bits: max angle error {worst * 180 / Math.PI:F4} deg");
        }

        /// <summary>In double, so the measurement is not itself limited by float acos near 1.</summary>
        static float AngleBetween(Quat a, Quat b)
        {
            double d = Math.Abs((double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z + (double)a.w * b.w);
            double na = Math.Sqrt((double)a.x * a.x + (double)a.y * a.y + (double)a.z * a.z + (double)a.w * a.w);
            double nb = Math.Sqrt((double)b.x * b.x + (double)b.y * b.y + (double)b.z * b.z + (double)b.w * b.w);
            return (float)(2 * Math.Acos(Math.Min(1.0, d / (na * nb))));
        }

        [Test]
        public void QAndMinusQDecodeToTheSameRotation()
        {
            var rng = new Random(4);
            for (int i = 0; i < 100; i++)
            {
                Quat q = RandomRotation(rng);
                Assert.AreEqual(SmallestThree.Pack(q), SmallestThree.Pack(-q));
            }
        }

        [Test]
        public void FlagsSequenceAndTimeRoundTrip()
        {
            var rng = new Random(5);
            for (int combo = 0; combo < 16; combo++)
            {
                DeviceReading[] sent = Player(rng, new Vec3(1f, 1.6f, -2f));
                for (int d = 0; d < 3; d++)
                {
                    int c = (combo + 5 * d) & 15;
                    sent[d].connected = (c & 1) != 0;
                    sent[d].isTracked = (c & 2) != 0;
                    sent[d].trackingState = ((c & 4) != 0 ? DeviceTrackingFlags.Position : 0) | ((c & 8) != 0 ? DeviceTrackingFlags.Rotation : 0);
                }
                PlayerFrame got = Read(Frame(sent, (ushort)(60000 + combo), 1000.0 + combo / 7.0));
                Assert.AreEqual((ushort)(60000 + combo), got.sequence);
                Assert.AreEqual(PlayerMessage.TimeOf(1000.0 + combo / 7.0), got.time);
                for (int d = 0; d < 3; d++)
                {
                    Assert.AreEqual(sent[d].connected, got[d].connected);
                    Assert.AreEqual(sent[d].isTracked, got[d].isTracked);
                    Assert.AreEqual(sent[d].trackingState, got[d].trackingState);
                }
            }
        }

        [Test]
        public void TimeCodesWrapAndDifferTheShortWay()
        {
            Assert.AreEqual(0u, PlayerMessage.TimeOf(1677.7216));
            Assert.AreEqual(1u, PlayerMessage.TimeOf(1677.7217));
            Assert.AreEqual(PlayerMessage.TimeModulus - 10, PlayerMessage.TimeOf(-0.001));
            Assert.AreEqual(0u, PlayerMessage.TimeOf(double.NaN));
            Assert.AreEqual(20, PlayerMessage.TimeDifference(PlayerMessage.TimeOf(0.001), PlayerMessage.TimeOf(-0.001)));
            Assert.AreEqual(-20, PlayerMessage.TimeDifference(PlayerMessage.TimeOf(-0.001), PlayerMessage.TimeOf(0.001)));
            var rng = new Random(6);
            for (int i = 0; i < 1000; i++)
            {
                double a = rng.NextDouble() * 1e5, delta = (rng.NextDouble() * 2 - 1) * 800;
                int diff = PlayerMessage.TimeDifference(PlayerMessage.TimeOf(a + delta), PlayerMessage.TimeOf(a));
                Assert.AreEqual(delta / PlayerMessage.TimeStep, diff, 1.01, "time error at most half a step each side");
            }
        }

        [Test]
        public void WhatCannotBeSentGoesAsNotValid()
        {
            var rng = new Random(7);
            DeviceReading[] sent = Player(rng, new Vec3(0f, 1.7f, 0f));
            sent[1].position = sent[0].position + new Vec3(3.5f, 0f, 0f); // beyond a controller's offset range
            sent[2].rotation = new Quat(float.NaN, 0f, 0f, 1f);
            PlayerFrame got = Read(Frame(sent));
            Assert.AreEqual(DeviceTrackingFlags.Rotation, got.left.trackingState, "left: position not valid");
            Assert.IsTrue(got.left.isTracked, "the runtime's isTracked is passed on as it was");
            Assert.AreEqual(DeviceTrackingFlags.Position, got.right.trackingState, "right: rotation not valid");
            Assert.AreEqual(Quat.Identity, got.right.rotation);

            sent = Player(rng, new Vec3(900f, 1.7f, 0f)); // the head beyond its range: controllers lose their anchor
            got = Read(Frame(sent));
            Assert.AreEqual(DeviceTrackingFlags.Rotation, got.head.trackingState);
            Assert.AreEqual(DeviceTrackingFlags.Rotation, got.left.trackingState);

            sent = Player(rng, new Vec3(0f, 1.7f, 0f));
            sent[0].position = new Vec3(float.PositiveInfinity, 0f, 0f);
            got = Read(Frame(sent));
            Assert.AreEqual(DeviceTrackingFlags.Rotation, got.head.trackingState);
            Assert.IsTrue(got.head.position.IsFinite);
        }

        [Test]
        public void TheHeadAnchorsTheControllersEvenWhenUntracked()
        {
            var rng = new Random(8);
            DeviceReading[] sent = Player(rng, new Vec3(5f, 1.7f, 5f));
            sent[0].isTracked = false;
            sent[0].trackingState = DeviceTrackingFlags.Rotation;
            PlayerFrame got = Read(Frame(sent));
            Assert.AreEqual(sent[1].position.x, got.left.position.x, 1e-4);
            Assert.AreEqual(DeviceTrackingFlags.PositionAndRotation, got.left.trackingState);
        }

        [Test]
        public void BodyRoundTripsWithinHalfAStep()
        {
            BodyShape shape = BodyShape.Default.Scaled(1.1f);
            var bytes = new byte[PlayerMessage.BodySize];
            Assert.AreEqual(PlayerMessage.BodySize, PlayerMessage.WriteBody(shape, 200, bytes));
            Assert.AreEqual(PlayerMessageError.None, PlayerMessage.TryReadBody(bytes, out BodyShape back, out byte revision));
            Assert.AreEqual(200, revision);
            for (int j = 0; j < Skeleton.JointCount; j++)
                for (int k = 0; k < 3; k++)
                    Assert.AreEqual(shape[j][k], back[j][k], 0.5e-4 + 1e-7, $"joint {j} axis {k}");
            Assert.AreEqual(shape.Height, back.Height, 2e-4);
            Assert.AreEqual(0, PlayerMessage.WriteBody(default(BodyShape), 0, bytes), "an invalid shape is not sent");
        }

        [Test]
        public void EveryBadMessageKindIsRefusedWithItsReason()
        {
            var rng = new Random(9);
            byte[] good = Frame(Player(rng, new Vec3(0f, 1.7f, 0f)));
            Assert.AreEqual(PlayerMessageError.None, PlayerMessage.TryReadFrame(good, out _));

            Assert.AreEqual(PlayerMessageError.Truncated, PlayerMessage.TryReadFrame(ReadOnlySpan<byte>.Empty, out _));
            for (int n = 1; n < good.Length; n++)
                Assert.AreEqual(PlayerMessageError.Truncated, PlayerMessage.TryReadFrame(new ReadOnlySpan<byte>(good, 0, n), out _), $"{n} bytes");
            var longer = new byte[good.Length + 1];
            good.CopyTo(longer, 0);
            Assert.AreEqual(PlayerMessageError.Oversized, PlayerMessage.TryReadFrame(longer, out _));

            byte[] m = (byte[])good.Clone();
            m[0] = (byte)((2 << 4) | 1);
            Reseal(m);
            Assert.AreEqual(PlayerMessageError.WrongVersion, PlayerMessage.TryReadFrame(m, out _));

            m = (byte[])good.Clone();
            m[0] = (byte)((PlayerMessage.Version << 4) | 9);
            Assert.AreEqual(PlayerMessageError.UnknownKind, PlayerMessage.TryReadFrame(m, out _));

            // Every single-bit error in the body of the message is caught by the CRC (a CRC-16 catches them all).
            for (int bit = 8; bit < good.Length * 8; bit++)
            {
                m = (byte[])good.Clone();
                m[bit / 8] ^= (byte)(1 << (bit % 8));
                Assert.AreEqual(PlayerMessageError.BadChecksum, PlayerMessage.TryReadFrame(m, out _), $"bit {bit}");
            }

            m = (byte[])good.Clone();
            m[7] |= 0x80; // a reserved flag bit
            Reseal(m);
            Assert.AreEqual(PlayerMessageError.InvalidValue, PlayerMessage.TryReadFrame(m, out _));

            m = (byte[])good.Clone();
            // Smallest three with all three sent components at their maximum: their squares sum to 1.5.
            uint impossible = (3u << 30) | (1022u << 20) | (1022u << 10) | 1022u;
            System.Buffers.Binary.BinaryPrimitives.WriteUInt32LittleEndian(new Span<byte>(m, 33, 4), impossible);
            Reseal(m);
            Assert.AreEqual(PlayerMessageError.InvalidValue, PlayerMessage.TryReadFrame(m, out PlayerFrame refused));
            Assert.AreEqual(default(PlayerFrame).sequence, refused.sequence);

            m = (byte[])good.Clone();
            System.Buffers.Binary.BinaryPrimitives.WriteUInt32LittleEndian(new Span<byte>(m, 33, 4), (3u << 30) | (511u << 20) | (511u << 10) | 1023u);
            Reseal(m);
            Assert.AreEqual(PlayerMessageError.InvalidValue, PlayerMessage.TryReadFrame(m, out _), "code 1023 is never written");

            var body = new byte[PlayerMessage.BodySize];
            Assert.AreEqual(PlayerMessage.BodySize, PlayerMessage.WriteBody(BodyShape.Default, 1, body));
            body[2] = 0; body[3] = 0; body[4] = 0; body[5] = 0; body[6] = 0; body[7] = 0; // a zero-length bone
            Reseal(body);
            Assert.AreEqual(PlayerMessageError.InvalidValue, PlayerMessage.TryReadBody(body, out _, out _));
            Assert.AreEqual(PlayerMessageError.UnknownKind, PlayerMessage.TryReadBody(good, out _, out _), "a frame is no body");
        }

        [Test]
        public void SizeOfReadsTheKind()
        {
            var rng = new Random(10);
            Assert.AreEqual(PlayerMessage.FrameSize, PlayerMessage.SizeOf(Frame(Player(rng, Vec3.Zero))));
            var body = new byte[PlayerMessage.BodySize];
            PlayerMessage.WriteBody(BodyShape.Default, 0, body);
            Assert.AreEqual(PlayerMessage.BodySize, PlayerMessage.SizeOf(body));
            Assert.AreEqual(0, PlayerMessage.SizeOf(new byte[] { 0x21 }));
            Assert.AreEqual(0, PlayerMessage.WriteFrame(default, new byte[PlayerMessage.FrameSize - 1]));
        }

        [Test]
        public void EncodingAndDecodingAllocateNothing()
        {
            var rng = new Random(11);
            DeviceReading[] readings = Player(rng, new Vec3(0f, 1.7f, 0f));
            var buffer = new byte[PlayerMessage.MaxSize];
            var sender = RemotePlayerSender.Create();
            sender.SetBody(BodyShape.Default);
            AllocationMeter.AssertNoAllocation(1000, i =>
            {
                int n = sender.WriteFrame(i / 60.0, readings, buffer);
                PlayerMessage.TryReadFrame(new ReadOnlySpan<byte>(buffer, 0, n), out _);
                n = sender.WriteBody(i / 60.0, buffer);
                PlayerMessage.TryReadBody(new ReadOnlySpan<byte>(buffer, 0, n), out _, out _);
            }, "PlayerMessage write + read");
        }
    }
}
