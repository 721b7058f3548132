using System;
using System.Text.RegularExpressions;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.TestTools;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>The component end to end with the bundled model and a scripted headset (PlayMode, manual update).</summary>
    public class EgoMDMBodyTests
    {
        /// <summary>A user walking forward with both controllers tracked at hip height.</summary>
        sealed class WalkingSource : IDeviceSource
        {
            public double time;

            public void Read(Span<DeviceReading> readings)
            {
                var head = new Vec3(0.1f * (float)Math.Sin(time), 1.65f, 0.5f * (float)time);
                Quat yaw = Quat.YawRotation(0.2f * (float)Math.Sin(0.5 * time));
                readings[0] = Reading(head, yaw);
                readings[1] = Reading(head + yaw * new Vec3(-0.25f, -0.5f, 0.25f), yaw);
                readings[2] = Reading(head + yaw * new Vec3(0.25f, -0.5f, 0.25f), yaw);
            }

            DeviceReading Reading(Vec3 p, Quat q) => new DeviceReading
            {
                connected = true,
                isTracked = true,
                trackingState = DeviceTrackingFlags.PositionAndRotation,
                position = p,
                rotation = q,
                timestamp = time,
            };
        }

        GameObject m_Object;

        [TearDown]
        public void TearDown()
        {
            if (m_Object != null) UnityEngine.Object.DestroyImmediate(m_Object);
            m_Object = null;
        }

        EgoMDMBody Create(WalkingSource source, bool withModel)
        {
            m_Object = new GameObject("EgoMDMBodyTests");
            m_Object.SetActive(false);
            EgoMDMBody body = m_Object.AddComponent<EgoMDMBody>();
            body.manualUpdate = true;
            body.deviceSource = source;
            if (withModel)
            {
                body.encoderModel = TestModels.Encoder;
                body.denoiserModel = TestModels.Denoiser;
            }
            body.modelManifest = TestModels.Manifest;
            m_Object.SetActive(true);
            return body;
        }

        static void Run(EgoMDMBody body, WalkingSource source, int frames, double from)
        {
            for (int i = 0; i < frames; i++)
            {
                source.time = from + i / 72.0;
                body.Evaluate(source.time);
            }
        }

        [Test]
        public void AMissingModelDisablesTheComponentWithOneMessage()
        {
            LogAssert.Expect(LogType.Error, new Regex("no encoder model is assigned.*disables itself"));
            EgoMDMBody body = Create(new WalkingSource(), false);
            Assert.IsFalse(body.enabled);
            Assert.IsFalse(body.isReady);
            body.Evaluate(1.0); // does nothing, throws nothing
        }

        [Test]
        public void AWalkingHeadsetDrivesTheBodyAndRaisesAnEventPerPose()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            Assert.IsTrue(body.isReady, "model and avatar bound");
            int updates = 0;
            body.poseUpdated += b => updates++;
            Run(body, source, 144, 0.0);
            Assert.Greater(updates, 100);
            Vec3 head = body.currentPose.Position((int)Joint.Head);
            Assert.IsTrue(head.IsFinite);
            Assert.AreEqual(0.5f * (float)source.time, head.z, 0.15f, "the head follows the headset forward");
        }

        [Test]
        public void SteadyStateFramesAllocateNothing()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            Assert.IsTrue(body.isReady);
            Run(body, source, 120, 0.0); // warm-up: first ticks, pools, job compilation
            long before = GC.GetTotalMemory(false);
            int collections = GC.CollectionCount(0);
            Run(body, source, 240, 120 / 72.0);
            long after = GC.GetTotalMemory(false);
            Assert.AreEqual(collections, GC.CollectionCount(0), "no collection ran during the measured frames");
            Assert.AreEqual(before, after, "bytes allocated over 240 frames after warm-up");
        }
    }
}
