#if ENABLE_INPUT_SYSTEM && EGOMDM_INPUT_SYSTEM && EGOMDM_XR_MODULE && (ENABLE_VR || UNITY_GAMECORE)
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;
using NUnit.Framework;
using UnityEngine;
using UnityEngine.InputSystem;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>
    /// The Unity runtime against the headless pipeline: fake Input System devices (headset and two controllers,
    /// reporting the grip poses the session's controllers come from) play the start of a bundled session into the
    /// body prefab, and for every evaluation of Tests/Golden/headless_poses.txt the tracker's pose and the driven
    /// humanoid's bones match the poses the core tracker computed for the same samples, at the same times, on ONNX
    /// Runtime (DotNet~/EgoMDM.Runtime.Tests/HeadlessPoseGolden.cs; EGOMDM_WRITE_GOLDEN=1 rewrites it).
    /// </summary>
    public class HeadlessParityTests : InputTestFixture
    {
        /// <summary>
        /// Joint distance allowed between the prefab's pose and the headless one (m). The two run the same core code
        /// on the same samples; what differs is the networks' float32 arithmetic (Sentis' Burst kernels against ONNX
        /// Runtime's: other summation orders, other exp/tanh approximations) and the Burst-compiled decode. A relative
        /// error of 1e-4 on every network output moves the joints by a fraction of a millimetre over the whole range
        /// (HeadlessPoseGoldenTests, FloatRounding...), while a pose one tick off, a missed sample or other settings
        /// move some joint by centimetres: 5 mm lies between the two.
        /// </summary>
        const float PoseTolerance = 0.005f;
        /// <summary>Bone to golden joint distance allowed (m): the pose's tolerance plus the driver's own, the 1 cm
        /// SessionPlaybackTests allows between the humanoid's bones and the tracker's joints (the mannequin's
        /// proportions and Mecanim's bone placement).</summary>
        const float BoneTolerance = PoseTolerance + 0.01f;
        /// <summary>The golden's times are written to 17 digits after subtracting the offset.</summary>
        const double TimeTolerance = 1e-9;

        readonly List<GameObject> _created = new List<GameObject>();

        public override void TearDown()
        {
            foreach (GameObject go in _created) if (go != null) UnityEngine.Object.DestroyImmediate(go);
            _created.Clear();
            base.TearDown();
        }

        [Test]
        public void TheHumanoidMatchesTheHeadlessPipelineOnTheSameSession()
        {
            HeadlessPoses golden = HeadlessPoses.Load(Path.GetFullPath(PackageAssets.PackageRoot + "/Tests/Golden/" + HeadlessPoses.FileName));
            var rig = new FakeXRRig(this);
            rig.SetPresence(true, 0.5);
            Transform space = PlaybackBodies.CreateTrackingSpace(_created);
            EgoMDMBody body = PlaybackBodies.Create("Headless parity", new InputSystemDeviceSource(space), space, _created);

            // The golden holds one model's poses: another model in the prefab is a stale golden, not a parity failure.
            Assert.IsNotNull(body.modelManifest, "the prefab's model manifest");
            ModelManifest manifest = ModelManifest.Parse(body.modelManifest.text, "the prefab's " + ModelManifest.FileName);
            Assert.IsTrue(manifest.EncoderSha256 == golden.encoderSha256 && manifest.DenoiserSha256 == golden.denoiserSha256,
                $"the prefab's model (encoder {manifest.EncoderSha256}, denoiser {manifest.DenoiserSha256}) is not the one " +
                $"{HeadlessPoses.FileName} was written with (encoder {golden.encoderSha256}, denoiser {golden.denoiserSha256}); " +
                "regenerate it: EGOMDM_WRITE_GOLDEN=1 dotnet test DotNet~/EgoMDM.Runtime.Tests --filter HeadlessPoseGolden");
            Assert.AreEqual(golden.displayDelay, body.settings.displayDelay, "the prefab's display delay is the golden's");

            Session session = PackageAssets.LoadSession(golden.session);
            DeviceSample[] samples = SessionDeviceSource.SortedSamples(session, golden.timeOffset, body.settings.controllerProfile);
            List<double> times = PlaybackSchedule.StepTimes(samples, golden.frames);
            Assert.AreEqual(golden.frames, times.Count, "evaluation times in " + golden.session);
            Animator[] animators = body.gameObject.GetComponentsInChildren<Animator>(true);
            Assert.AreEqual(1, animators.Length, "the body drives one humanoid (the mannequin by default)");
            Animator humanoid = animators[0];

            int next = 0;
            float worstPose = 0f, worstBone = 0f;
            string worstPoseAt = "", worstBoneAt = "";
            for (int f = 0; f < golden.frames; f++)
            {
                double t = times[f];
                Assert.AreEqual(golden.times[f] + golden.timeOffset, t, TimeTolerance, "evaluation " + f + ": the golden's schedule");
                for (; next < samples.Length && samples[next].pose.timestamp <= t; next++)
                    rig.Feed((Device)samples[next].device, samples[next].pose);
                body.Evaluate(t);
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    Vec3 expected = golden.Joint(f, j);
                    float pose = (body.currentPose.Position(j) - expected).Length;
                    if (!(pose <= worstPose)) { worstPose = pose; worstPoseAt = HumanoidMap.BoneName(j) + " at evaluation " + f; }
                    Transform bone = humanoid.GetBoneTransform(HumanoidBones.Of(j));
                    float distance = (bone.position - space.TransformPoint(expected.ToVector3())).magnitude;
                    if (!(distance <= worstBone)) { worstBone = distance; worstBoneAt = HumanoidMap.BoneName(j) + " at evaluation " + f; }
                }
            }
            Assert.That(worstPose, Is.LessThanOrEqualTo(PoseTolerance), "the tracker's joints against the headless ones (m), worst: " + worstPoseAt);
            Assert.That(worstBone, Is.LessThanOrEqualTo(BoneTolerance), "the humanoid's bones against the headless joints (m), worst: " + worstBoneAt);
        }
    }
}
#endif
