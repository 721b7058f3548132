#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
using System;
using System.Collections.Generic;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.InputSystem;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// End to end: a bundled session played by fake Input System devices (headset and two controllers, reporting the
    /// grip poses the session's controllers come from) drives the package's body prefab, and the result is compared
    /// with the same prefab fed the same readings without the Input System (<see cref="SessionDeviceSource"/>: the
    /// same model, seed and pipeline). Both bodies evaluate at every sample time, so both see exactly the same samples.
    /// </summary>
    public class SessionPlaybackTests : InputTestFixture
    {
        /// <summary>Bone to joint distance allowed between the driven humanoid and the reference pose (m).</summary>
        const float BoneTolerance = 0.01f;
        /// <summary>Joint distance allowed between the two pipelines' poses (m): the same inputs, so rounding only.</summary>
        const float PoseTolerance = 1e-4f;
        /// <summary>Sessions start at t = 0; the Input System takes 0 for "never updated", so both paths run later.</summary>
        const double TimeOffset = 10.0;
        const int Steps = 300;

        readonly List<GameObject> _created = new List<GameObject>();

        public override void TearDown()
        {
            foreach (GameObject go in _created) if (go != null) UnityEngine.Object.DestroyImmediate(go);
            _created.Clear();
            base.TearDown();
        }

        EgoMDMBody CreateBody(string name, IDeviceSource source, Transform space) => PlaybackBodies.Create(name, source, space, _created);

        Transform CreateTrackingSpace() => PlaybackBodies.CreateTrackingSpace(_created);

        static List<double> StepTimes(DeviceSample[] samples, int count) => PlaybackSchedule.StepTimes(samples, count);

        [TestCase("dataset-2_walk-turn-left_youthful_001.egosession")]
        [TestCase("martial_04.egosession")]
        public void TheHumanoidFollowsASessionThroughTheInputSystemAsWithoutIt(string file)
        {
            Session session = PackageAssets.LoadSession(file);
            DeviceSample[] samples = SessionDeviceSource.SortedSamples(session, TimeOffset);
            Assert.That(samples.Length, Is.GreaterThan(3 * Steps), "the session has samples");
            // A stretch with the left controller out of view, as OpenXR reports it: untracked, rotation only.
            double maskFrom = samples[0].pose.timestamp + 1.0, maskTo = maskFrom + 0.5;
            for (int i = 0; i < samples.Length; i++)
                if (samples[i].device == (int)Device.LeftController && samples[i].pose.timestamp >= maskFrom && samples[i].pose.timestamp < maskTo)
                    samples[i].pose.isTracked = false;

            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            Transform space = CreateTrackingSpace();
            var live = new InputSystemDeviceSource(space);
            var reference = new SessionDeviceSource(samples);
            EgoMDMBody viaInputSystem = CreateBody("Via Input System", live, space);
            EgoMDMBody viaCore = CreateBody("Via session samples", reference, space);
            Animator[] animators = viaInputSystem.gameObject.GetComponentsInChildren<Animator>(true);
            Assert.AreEqual(1, animators.Length, "the body drives one humanoid (the mannequin by default)");
            Animator humanoid = animators[0];

            var liveReadings = new DeviceReading[DevicePose.DeviceCount];
            var referenceReadings = new DeviceReading[DevicePose.DeviceCount];
            int next = 0, compared = 0;
            float worstBone = 0f, worstPose = 0f;
            foreach (double t in StepTimes(samples, Steps))
            {
                for (; next < samples.Length && samples[next].pose.timestamp <= t; next++)
                    rig.Feed((Device)samples[next].device, samples[next].pose);
                reference.AdvanceTo(t);

                live.Read(liveReadings);
                reference.Read(referenceReadings);
                for (int d = 0; d < DevicePose.DeviceCount; d++)
                {
                    Assert.AreEqual(referenceReadings[d].position, liveReadings[d].position, "device " + d + " at " + t);
                    Assert.AreEqual(referenceReadings[d].rotation, liveReadings[d].rotation, "device " + d + " at " + t);
                    Assert.AreEqual(referenceReadings[d].isTracked, liveReadings[d].isTracked, "device " + d + " at " + t);
                    Assert.AreEqual(referenceReadings[d].trackingState, liveReadings[d].trackingState, "device " + d + " at " + t);
                    Assert.AreEqual(referenceReadings[d].timestamp, liveReadings[d].timestamp, 1e-6, "device " + d + " at " + t);
                }

                viaInputSystem.Evaluate(t);
                viaCore.Evaluate(t);
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    Vector3 expected = space.TransformPoint(viaCore.currentPose.Position(j).ToVector3());
                    Transform bone = humanoid.GetBoneTransform(HumanoidBones.Of(j));
                    worstBone = Mathf.Max(worstBone, (bone.position - expected).magnitude);
                    worstPose = Mathf.Max(worstPose, (viaInputSystem.currentPose.Position(j) - viaCore.currentPose.Position(j)).Length);
                    Assert.IsFalse(float.IsNaN(bone.position.x), HumanoidMap.BoneName(j) + " at " + t);
                }
                compared++;
            }
            Assert.AreEqual(Steps, compared);
            Assert.That(worstPose, Is.LessThanOrEqualTo(PoseTolerance), "the two pipelines' joints (m)");
            Assert.That(worstBone, Is.LessThanOrEqualTo(BoneTolerance), "the humanoid's bones against the reference joints (m)");
        }

        [Test]
        public void AFrameAllocatesNothingAfterWarmUpAndADisconnectMidSessionNeverThrows()
        {
            Session session = PackageAssets.LoadSession("dataset-2_wave-both-hands_elderly_001.egosession");
            DeviceSample[] samples = SessionDeviceSource.SortedSamples(session, TimeOffset);
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            Transform space = CreateTrackingSpace();
            EgoMDMBody body = CreateBody("Allocation", new InputSystemDeviceSource(space), space);

            var allocations = new GcAllocations();
            int next = 0, measured = 0;
            List<double> times = StepTimes(samples, 240);
            for (int step = 0; step < times.Count; step++)
            {
                double t = times[step];
                if (step == 200) rig.Disconnect(Device.RightController);
                for (; next < samples.Length && samples[next].pose.timestamp <= t; next++)
                    if (rig.Of((Device)samples[next].device) != null) rig.Feed((Device)samples[next].device, samples[next].pose);
                if (step < 120 || step >= 200) Assert.DoesNotThrow(() => body.Evaluate(t), "step " + step);
                else
                {
                    allocations.Measure(() => body.Evaluate(t));
                    measured++;
                }
            }
            Assert.AreEqual(80, measured);
            Assert.AreEqual(0, allocations.Count, "GC allocations in 80 frames after warm-up");
            for (int j = 0; j < Skeleton.JointCount; j++)
                Assert.IsTrue(body.currentPose.Position(j).IsFinite, "after the disconnect: " + HumanoidMap.BoneName(j));
        }
    }
}
#endif
