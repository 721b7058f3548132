using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.XR;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>PlayMode, without a headset (as in CI): every device is absent, so the fallbacks are what shows.</summary>
    public class XRDeviceSourceTests
    {
        [Test]
        public void AnAbsentDeviceIsUntrackedAndKeepsItsLastPose()
        {
            var pose = new DevicePose(new Vec3(1f, 2f, 3f), new Quat(0f, 0.6f, 0f, 0.8f), true, 0.5);
            bool present = XRDeviceSource.Read(default(InputDevice), 1.25, ref pose);
            Assert.IsFalse(present);
            Assert.IsFalse(pose.isTracked);
            Assert.AreEqual(1.25, pose.timestamp);
            Assert.AreEqual(new Vec3(1f, 2f, 3f), pose.position);
            Assert.AreEqual(new Quat(0f, 0.6f, 0f, 0.8f), pose.rotation);
        }

        [Test]
        public void WithoutDevicesEveryPoseIsUntrackedWithIdentityRotation()
        {
            if (InputDevices.GetDeviceAtXRNode(XRNode.Head).isValid) Assert.Ignore("a headset is connected");
            var go = new GameObject("XRDeviceSourceTests");
            try
            {
                var source = go.AddComponent<XRDeviceSource>();
                int polls = 0;
                source.Polled += s => polls++;
                source.Poll(2.0);
                Assert.AreEqual(1, polls);
                Assert.AreEqual(DevicePose.DeviceCount, source.Poses.Length);
                for (int d = 0; d < DevicePose.DeviceCount; d++)
                {
                    DevicePose p = source[(Device)d];
                    Assert.IsFalse(p.isTracked, "device " + d);
                    Assert.AreEqual(Quat.Identity, p.rotation);
                    Assert.AreEqual(2.0, p.timestamp);
                }
            }
            finally
            {
                Object.DestroyImmediate(go);
            }
        }
    }
}
