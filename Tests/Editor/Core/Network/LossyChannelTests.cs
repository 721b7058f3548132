using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class LossyChannelTests
    {
        /// <summary>Sends n numbered messages at 60 Hz and drains the channel; returns the delivered numbers in order.</summary>
        static int[] Run(LossyChannel channel, int n, out int corruptedSeen)
        {
            var got = new System.Collections.Generic.List<int>();
            var buffer = new byte[16];
            corruptedSeen = 0;
            for (int i = 0; i < n + 120; i++)
            {
                double t = i / 60.0;
                if (i < n) channel.Send(new byte[] { (byte)i, (byte)(i >> 8), (byte)~i, (byte)~(i >> 8) }, t);
                int len;
                while ((len = channel.Receive(t, buffer)) > 0)
                {
                    Assert.AreEqual(4, len);
                    if ((byte)~buffer[0] != buffer[2] || (byte)~buffer[1] != buffer[3]) { corruptedSeen++; continue; }
                    got.Add(buffer[0] | (buffer[1] << 8));
                }
            }
            return got.ToArray();
        }

        [Test]
        public void ASeedGivesTheSameRun()
        {
            var s = new LossyChannelSettings { loss = 0.2, latency = 0.03, jitter = 0.1, duplicate = 0.05, corruption = 0.02 };
            int[] a = Run(new LossyChannel(s, 42), 2000, out _);
            int[] b = Run(new LossyChannel(s, 42), 2000, out _);
            int[] c = Run(new LossyChannel(s, 43), 2000, out _);
            CollectionAssert.AreEqual(a, b);
            CollectionAssert.AreNotEqual(a, c);
        }

        [Test]
        public void LossDuplicationCorruptionAndReorderingHappenAtTheirRates()
        {
            var s = new LossyChannelSettings { loss = 0.2, latency = 0.03, jitter = 0.1, duplicate = 0.05, corruption = 0.02 };
            var ch = new LossyChannel(s, 7);
            int[] got = Run(ch, 10000, out int corrupted);
            Assert.AreEqual(10000, ch.Sent);
            Assert.AreEqual(0.2, ch.Lost / 10000.0, 0.015);
            Assert.AreEqual(0.05, ch.Duplicated / 8000.0, 0.01);
            Assert.AreEqual(corrupted, ch.Corrupted, "each corruption flips one bit of a delivered message");
            Assert.AreEqual(ch.Delivered, got.Length + corrupted);
            Assert.AreEqual(0, ch.InFlight);
            int reordered = 0, newest = -1;
            foreach (int i in got) { if (i < newest) reordered++; else newest = i; }
            Assert.That(reordered, Is.GreaterThan(1000), "100 ms of jitter at 60 Hz reorders");
        }

        [Test]
        public void WithoutJitterNothingIsReorderedAndDeliveryWaitsForTheLatency()
        {
            var ch = new LossyChannel(new LossyChannelSettings { latency = 0.05 }, 1);
            var buffer = new byte[8];
            ch.Send(new byte[] { 1 }, 0.0);
            Assert.AreEqual(0, ch.Receive(0.049, buffer));
            Assert.AreEqual(1, ch.Receive(0.05, buffer));
            int[] got = Run(new LossyChannel(new LossyChannelSettings { latency = 0.05 }, 1), 500, out _);
            for (int i = 0; i < got.Length; i++) Assert.AreEqual(i, got[i]);
        }

        [Test]
        public void AFullChannelLosesAndCounts()
        {
            var ch = new LossyChannel(new LossyChannelSettings { latency = 1.0 }, 1, capacity: 4, maxMessageSize: 8);
            for (int i = 0; i < 6; i++) ch.Send(new byte[] { (byte)i }, 0.0);
            Assert.AreEqual(2, ch.Overflowed);
            Assert.AreEqual(4, ch.InFlight);
            Assert.IsFalse(ch.Send(new byte[9], 0.0), "longer than the channel's largest message");
        }
    }
}
