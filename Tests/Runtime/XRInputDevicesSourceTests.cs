using System;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.XR;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>PlayMode, without a headset (as in CI): every device is absent, so the fallbacks are what shows.</summary>
    public class XRInputDevicesSourceTests
    {
        [Test]
        public void AnAbsentDeviceReadsAsDisconnected()
        {
            var presence = new XRPresenceSensor();
            DeviceReading r = XRInputDevicesSource.Read(default(InputDevice), 1.25, true, ref presence);
            Assert.IsFalse(r.connected);
            Assert.IsFalse(r.isTracked);
            Assert.AreEqual(DeviceTrackingFlags.None, r.trackingState);
            Assert.AreEqual(1.25, r.timestamp);
            Assert.AreEqual(Quat.Identity, r.rotation);
        }

        [Test]
        public void WithoutDevicesEveryReadingIsDisconnectedAndTimestampsAdvance()
        {
            if (InputDevices.GetDeviceAtXRNode(XRNode.Head).isValid) Assert.Ignore("a headset is connected");
            var go = new GameObject("XRInputDevicesSourceTests");
            try
            {
                IDeviceSource source = new XRInputDevicesSource(go.transform);
                var readings = new DeviceReading[DevicePose.DeviceCount];
                source.Read(readings);
                double first = readings[0].timestamp;
                for (int d = 0; d < DevicePose.DeviceCount; d++)
                {
                    Assert.IsFalse(readings[d].connected, "device " + d);
                    Assert.IsFalse(readings[d].isTracked, "device " + d);
                    Assert.AreEqual(Quat.Identity, readings[d].rotation);
                    Assert.AreEqual(first, readings[d].timestamp, "one frame's readings share the moment they were read");
                }
                Assert.That(first, Is.GreaterThan(0.0));
                // realtimeSinceStartup is read live, not once per frame: a later read within the frame is later.
                System.Threading.Thread.Sleep(5);
                source.Read(readings);
                Assert.That(readings[0].timestamp, Is.GreaterThan(first), "the next read's time");
            }
            finally
            {
                UnityEngine.Object.DestroyImmediate(go);
            }
        }
    }
}
