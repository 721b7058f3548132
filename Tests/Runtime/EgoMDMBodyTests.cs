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

        /// <summary>No XR device at all: every reading disconnected.</summary>
        sealed class NoDevices : IDeviceSource
        {
            public void Read(Span<DeviceReading> readings)
            {
                for (int d = 0; d < readings.Length; d++) readings[d] = DeviceReading.Disconnected(0.0);
            }
        }

        GameObject m_Object;

        [TearDown]
        public void TearDown()
        {
            if (m_Object != null) UnityEngine.Object.DestroyImmediate(m_Object);
            m_Object = null;
        }

        EgoMDMBody Create(IDeviceSource source, bool withModel)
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
        public void ANewHeightReachesBothTheDecodedBodyAndTheAvatarsScale()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            Run(body, source, 72, 0.0);
            Animator[] animators = body.gameObject.GetComponentsInChildren<Animator>(true);
            Assert.AreEqual(1, animators.Length, "the mannequin built at enable");
            Animator mannequin = animators[0];
            Assert.That(mannequin.transform.localScale.y, Is.EqualTo(1f).Within(1e-3f), "a mannequin of the user's size");

            float h0 = BodyShape.Default.Height, h1 = 1.95f;
            Assert.IsTrue(body.SetUserHeight(h1));
            Assert.AreEqual(h1, body.userShape.Height, 1e-3f);
            Run(body, source, 72, 1.0);
            // The tracker decodes with the new body (Sample's forward kinematics keep its bone lengths exactly)...
            BodyShape shape = body.userShape;
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                float bone = (body.currentPose.Position(j) - body.currentPose.Position(Skeleton.Parent(j))).Length;
                Assert.AreEqual(shape.BoneLength(j), bone, 1e-3f, "bone of " + HumanoidMap.BoneName(j));
            }
            // ...and the driver scales the mannequin (built at the old height) by the ratio of the height spans.
            float expected = (h1 - BodyShape.HeightMargin) / (h0 - BodyShape.HeightMargin);
            Assert.That(mannequin.transform.localScale.y, Is.EqualTo(expected).Within(0.02f * expected));
        }

        [Test]
        public void AHeightChangedThroughTheSettingsAppliesWhilePlaying()
        {
            // The inspector writes the serialised settings and re-assigns them (EgoMDMBodyEditor.ApplyLive).
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            Run(body, source, 72, 0.0);
            EgoMDMBodySettings s = body.settings;
            s.userHeight = 1.55f;
            body.settings = s;
            Assert.AreEqual(1.55f, body.userShape.Height, 1e-3f, "the body takes the new height at once");
            Run(body, source, 72, 1.0);
            BodyShape shape = body.userShape;
            float bone = (body.currentPose.Position((int)Joint.LeftKnee) - body.currentPose.Position((int)Joint.LeftHip)).Length;
            Assert.AreEqual(shape.BoneLength((int)Joint.LeftKnee), bone, 1e-3f, "and decodes with it");

            s.userHeight = 3.5f; // refused by the core: the body stays as it was
            LogAssert.Expect(LogType.Warning, new Regex("the body is unchanged"));
            body.settings = s;
            Assert.AreEqual(1.55f, body.userShape.Height, 1e-3f);
        }

        [Test]
        public void AHeightMeasurementOfAWalkingUserGivesUpWithOneWarning()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            float before = body.userShape.Height;
            bool calibrated = false;
            body.heightCalibrated += b => calibrated = true;
            body.StartHeightCalibration();
            LogAssert.Expect(LogType.Warning, new Regex("height measurement gave up after 10 s"));
            Run(body, source, 72 * 12, 0.0);
            Assert.IsFalse(body.isCalibratingHeight, "stopped");
            Assert.IsFalse(calibrated);
            Assert.AreEqual(before, body.userShape.Height, "the height is unchanged");
        }

        [Test]
        public void NoHeadsetHoldsTheBodyWithOneWarning()
        {
            EgoMDMBody body = Create(new NoDevices(), true);
            Assert.IsTrue(body.isReady);
            Vec3 before = body.currentPose.Position((int)Joint.Head);
            LogAssert.Expect(LogType.Warning, new Regex("no tracked headset after 5 s"));
            for (int i = 0; i < 72 * 8; i++) body.Evaluate(10.0 + i / 72.0); // 8 s; one warning, not one per frame
            LogAssert.NoUnexpectedReceived();
            Assert.IsTrue(body.isReady, "still running, waiting for a headset");
            Assert.AreEqual(before, body.currentPose.Position((int)Joint.Head), "the rest pose is held");
        }

        [Test]
        public void AFailingPoseListenerIsLoggedAndTheBodyKeepsRunning()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            int calls = 0;
            body.poseUpdated += b => { calls++; throw new InvalidOperationException("listener failure"); };
            LogAssert.ignoreFailingMessages = true; // one exception is logged per pose
            try
            {
                Assert.DoesNotThrow(() => Run(body, source, 72, 0.0));
            }
            finally
            {
                LogAssert.ignoreFailingMessages = false;
            }
            Assert.Greater(calls, 30, "the listener is still called every pose");
            Assert.IsTrue(body.isReady);
        }

        [Test]
        public void SteadyStateFramesAllocateNothing()
        {
            var source = new WalkingSource();
            EgoMDMBody body = Create(source, true);
            Assert.IsTrue(body.isReady);
            Run(body, source, 120, 0.0); // warm-up: first ticks, pools, job compilation
            // The profiler's GC.Alloc marker on this thread (GetTotalMemory would also count the editor's other threads).
            var allocations = new GcAllocations();
            allocations.Measure(() => Run(body, source, 240, 120 / 72.0));
            Assert.AreEqual(0, allocations.Count, "GC allocations over 240 frames after warm-up");
            Assert.IsTrue(body.isReady, "still running");
        }
    }
}
