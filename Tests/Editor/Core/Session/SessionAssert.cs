using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>Exact comparison of sessions: the format stores floats bit for bit, so no tolerance is needed.</summary>
    public static class SessionAssert
    {
        public static void MetadataEqual(SessionMetadata e, SessionMetadata a)
        {
            Assert.AreEqual(e.creationTimeUnix, a.creationTimeUnix);
            Assert.AreEqual(e.userHeight, a.userHeight);
            Assert.AreEqual(e.bodyFrameRate, a.bodyFrameRate);
            Assert.AreEqual(e.devices.Count, a.devices.Count);
            for (int i = 0; i < e.devices.Count; i++)
            {
                Assert.AreEqual(e.devices[i].name, a.devices[i].name);
                Assert.AreEqual(e.devices[i].nominalRate, a.devices[i].nominalRate);
            }
            Assert.AreEqual(e.restOffsets == null, a.restOffsets == null);
            if (e.restOffsets != null) CollectionAssert.AreEqual(e.restOffsets, a.restOffsets);
            Assert.AreEqual(e.modelHash, a.modelHash);
            CollectionAssert.AreEqual(e.tags, a.tags);
        }

        public static void SampleEqual(DeviceSample e, DeviceSample a, string where)
        {
            Assert.AreEqual(e.device, a.device, where);
            Assert.AreEqual(e.pose.timestamp, a.pose.timestamp, where);
            Assert.AreEqual(e.pose.position, a.pose.position, where);
            Assert.AreEqual(e.pose.rotation, a.pose.rotation, where);
            Assert.AreEqual(e.pose.isTracked, a.pose.isTracked, where);
        }

        public static void FramesEqual(Session e, int eFrom, Session a, int aFrom, int count)
        {
            int J = SessionFormat.JointCount;
            for (int f = 0; f < count; f++)
            {
                Assert.AreEqual(e.frameTimes[eFrom + f], a.frameTimes[aFrom + f]);
                Assert.AreEqual(e.rootPositions[eFrom + f], a.rootPositions[aFrom + f]);
                for (int j = 0; j < J; j++)
                {
                    Assert.AreEqual(e.jointPositions[(eFrom + f) * J + j], a.jointPositions[(aFrom + f) * J + j]);
                    Assert.AreEqual(e.localRotations[(eFrom + f) * J + j], a.localRotations[(aFrom + f) * J + j]);
                }
            }
        }

        public static void SessionsEqual(Session e, Session a)
        {
            MetadataEqual(e.metadata, a.metadata);
            Assert.AreEqual(e.samples.Length, a.samples.Length, "sample count");
            for (int i = 0; i < e.samples.Length; i++) SampleEqual(e.samples[i], a.samples[i], "sample " + i);
            Assert.AreEqual(e.FrameCount, a.FrameCount, "frame count");
            FramesEqual(e, 0, a, 0, e.FrameCount);
        }
    }
}
