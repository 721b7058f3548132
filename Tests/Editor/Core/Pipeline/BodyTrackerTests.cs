using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class BodyTrackerTests
    {
        const double Dt = 1.0 / 60.0;
        static readonly Quat Facing = Quat.YawRotation(0.3f);

        // With an identity normalisation and a zero clean sample the decoded body stands upright, and the head anchor
        // puts its head joint where the HMD says (Anchor): an easy reference for where each tick put the body.
        static BodyTracker Create(out CountingEncoder encoder, out OracleDenoiser denoiser, int steps = 2)
        {
            encoder = new CountingEncoder();
            denoiser = new OracleDenoiser { RecordSteps = false };
            var settings = BodyTrackerSettings.Default;
            settings.samplingSteps = steps;
            settings.noiseSeed = 7;
            return new BodyTracker(encoder, denoiser, MotionModelInfo.Identity(125), settings);
        }

        static BodyTracker Create(int steps = 2) => Create(out _, out _, steps);

        static Vec3 Anchor(Vec3 hmd) => HeadAnchor.HeadFromHmd(hmd, Facing, BodyTrackerSettings.Default.shape);

        static Vec3 HeadOf(in BodyPose pose) => pose.Position((int)Joint.Head);

        static void Feed(BodyTracker t, double time, Vec3 head, bool leftOn = true, bool rightOn = true)
        {
            t.AddSample(Device.Head, new DevicePose(head, Facing, true, time));
            if (leftOn) t.AddSample(Device.LeftController, new DevicePose(head + new Vec3(-0.3f, -0.4f, 0.2f), Quat.Identity, true, time));
            if (rightOn) t.AddSample(Device.RightController, new DevicePose(head + new Vec3(0.3f, -0.4f, 0.2f), Quat.Identity, true, time));
        }

        static Vec3 Walk(double time) => new Vec3((float)(0.5 * time), 1.6f, (float)(0.2 * time));

        static void AssertFinite(in BodyPose pose)
        {
            Assert.IsTrue(pose.rootPosition.IsFinite);
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                Assert.IsTrue(pose.Position(j).IsFinite, "position " + j);
                Assert.IsTrue(pose.Local(j).IsFinite, "local " + j);
            }
        }

        [Test]
        public void TicksAt60HzFromSamplesAt90Hz()
        {
            var tracker = Create();
            for (int i = 0; i <= 90; i++) { double t = 10.0 + i / 90.0; Feed(tracker, t, Walk(t)); tracker.Update(t); }
            Assert.AreEqual(61, tracker.Counters.ticks, "ticks at 10 + k/60 for k = 0..60");
            Assert.AreEqual(11.0, tracker.CurrentTime, 1e-9);
            Assert.AreEqual(273, tracker.Counters.acceptedSamples);
            Vec3 head = HeadOf(tracker.CurrentPose);
            Assert.AreEqual(Anchor(Walk(11.0)).x, head.x, 1e-4);
            Assert.AreEqual(Anchor(Walk(11.0)).y, head.y, 1e-4);
            Assert.AreEqual(Anchor(Walk(11.0)).z, head.z, 1e-4);
        }

        [Test]
        public void ArrivalOrderWithinAFrameDoesNotMatter()
        {
            var a = Create();
            var b = Create();
            for (int i = 0; i < 30; i++)
            {
                double t = i / 72.0;
                Vec3 h = Walk(t);
                var head = new DevicePose(h, Facing, true, t);
                var left = new DevicePose(h + new Vec3(-0.3f, -0.5f, 0.1f), Facing, true, t);
                var right = new DevicePose(h + new Vec3(0.3f, -0.5f, 0.1f), Facing, true, t + 0.003);
                a.AddSample(Device.Head, head); a.AddSample(Device.LeftController, left); a.AddSample(Device.RightController, right);
                b.AddSample(Device.RightController, right); b.AddSample(Device.LeftController, left); b.AddSample(Device.Head, head);
                a.Update(t); b.Update(t);
            }
            Assert.AreEqual(a.Counters.ticks, b.Counters.ticks);
            CollectionAssert.AreEqual(a.LastCondition.ToArray(), b.LastCondition.ToArray());
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.AreEqual(a.CurrentPose.Position(j), b.CurrentPose.Position(j));
        }

        [Test]
        public void ANonFiniteSampleIsDroppedAndItsDeviceIsUntrackedForThatTick()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.LeftMask]);
            double t = 10 * Dt;
            Feed(tracker, t, Walk(t), leftOn: false);
            Assert.IsFalse(tracker.AddSample(Device.LeftController, new DevicePose(new Vec3(float.NaN, 0f, 0f), Quat.Identity, true, t)));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.droppedNonFinite);
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.LeftMask], "masked at the tick of the bad sample");
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.LeftPosition]);
            t = 11 * Dt;
            Feed(tracker, t, Walk(t));
            tracker.Update(t);
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.LeftMask], "tracked again at the next tick");
            Assert.IsFalse(tracker.AddSample(Device.RightController, new DevicePose(Vec3.Zero, new Quat(float.PositiveInfinity, 0, 0, 1), true, t + Dt)));
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Vec3.Zero, Quat.Identity, true, double.NaN)));
            Assert.AreEqual(3, tracker.Counters.droppedNonFinite);
            AssertFinite(tracker.CurrentPose);
        }

        [Test]
        public void ANonFiniteHeadSampleHoldsTheLastPose()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            BodyPose before = tracker.CurrentPose;
            double t = 10 * Dt;
            tracker.AddSample(Device.Head, new DevicePose(new Vec3(0f, float.NaN, 0f), Facing, true, t));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.heldTicks);
            Assert.AreEqual(before.Position(0), tracker.CurrentPose.Position(0));
        }

        [Test]
        public void AZeroQuaternionKeepsTheDevicesPreviousRotation()
        {
            var tracker = Create();
            for (int i = 0; i < 5; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            float[] rot6 = tracker.LastCondition.Slice(ConditionLayout.HeadRot6D, 6).ToArray();
            double t = 5 * Dt;
            Assert.IsTrue(tracker.AddSample(Device.Head, new DevicePose(Walk(t), new Quat(0f, 0f, 0f, 0f), true, t)));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.zeroRotations);
            float[] now = tracker.LastCondition.Slice(ConditionLayout.HeadRot6D, 6).ToArray();
            for (int i = 0; i < 6; i++) Assert.AreEqual(rot6[i], now[i], 1e-6, "rot6d " + i);
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.HeadAngularVelocity], 1e-4, "no spurious spin");
        }

        [Test]
        public void AZeroQuaternionBeforeAnyRotationIsIdentity()
        {
            var tracker = Create();
            tracker.AddSample(Device.Head, new DevicePose(Walk(0), default, true, 0.0));
            tracker.Update(0.0);
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.HeadRot6D], 1e-6, "m00 of identity");
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.HeadRot6D + 4], 1e-6, "m11 of identity");
        }

        [Test]
        public void RepeatedOrBackwardTimestampsAreDroppedAndCounted()
        {
            var tracker = Create();
            Feed(tracker, 1.0, Walk(1.0));
            tracker.Update(1.0);
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Walk(1.0), Facing, true, 1.0)), "repeat");
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Walk(0.9), Facing, true, 0.9)), "before the tick already run");
            Assert.IsFalse(tracker.AddSample(Device.LeftController, new DevicePose(Vec3.Zero, Facing, true, 0.5)));
            Assert.IsTrue(tracker.AddSample(Device.Head, new DevicePose(Walk(1.01), Facing, true, 1.01)));
            Assert.AreEqual(3, tracker.Counters.droppedOutOfOrder);
        }

        [Test]
        public void SamplesOfOneDeviceMayArriveOutOfOrderBeforeTheirTick()
        {
            var inOrder = Create();
            var shuffled = Create();
            // Without a fixed origin the first head sample to arrive would set it, and those differ here.
            inOrder.SetTickOrigin(0.0);
            shuffled.SetTickOrigin(0.0);
            for (int frame = 0; frame < 20; frame++)
            {
                // Two head and controller samples per 60 Hz frame (120 Hz), the later one delivered first.
                double a = frame / 60.0 + 0.002, b = a + 1.0 / 120.0;
                Feed(inOrder, a, Walk(a)); Feed(inOrder, b, Walk(b));
                Feed(shuffled, b, Walk(b)); Feed(shuffled, a, Walk(a));
                inOrder.Update(b); shuffled.Update(b);
            }
            Assert.AreEqual(0, shuffled.Counters.droppedOutOfOrder);
            Assert.AreEqual(inOrder.Counters.ticks, shuffled.Counters.ticks);
            CollectionAssert.AreEqual(inOrder.LastCondition.ToArray(), shuffled.LastCondition.ToArray());
        }

        [Test]
        public void AControllerThatDisappearsBecomesUntracked()
        {
            var tracker = Create();
            for (int i = 0; i < 60; i++)
            {
                double t = i * Dt;
                Feed(tracker, t, Walk(t), leftOn: i < 20);
                tracker.Update(t);
                if (i == 25) Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.LeftMask], "held within the timeout");
            }
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.LeftMask]);
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.RightMask]);
            AssertFinite(tracker.CurrentPose);
        }

        [Test]
        public void AVanishedHeadHoldsTheLastPoseAndRestartsVelocitiesOnReturn()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            BodyPose last = default;
            bool holding = false;
            int firstHeld = -1;
            for (int i = 10; i < 60; i++)
            {
                double t = i * Dt;
                tracker.AddSample(Device.LeftController, new DevicePose(Walk(t), Quat.Identity, true, t));
                tracker.Update(t);
                if (!holding && tracker.Counters.heldTicks > 0)
                {
                    holding = true;
                    // Newest head sample at tick 9; gone once it is older than the 0.25 s (15 tick) timeout.
                    Assert.That(i, Is.InRange(24, 25));
                    firstHeld = i;
                    last = tracker.CurrentPose;
                }
                else if (holding)
                    Assert.AreEqual(last.Position(20), tracker.CurrentPose.Position(20), "held at tick " + i);
            }
            long held = tracker.Counters.heldTicks;
            Assert.AreEqual(60 - firstHeld, held);
            double back = 60 * Dt;
            Feed(tracker, back, Walk(back) + new Vec3(0.5f, 0f, 0f));
            tracker.Update(back);
            Assert.AreEqual(held, tracker.Counters.heldTicks);
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.HeadLinearVelocity], "no velocity across the gap");
        }

        [Test]
        public void AnUntrackedHeadHoldsThePose()
        {
            var tracker = Create();
            for (int i = 0; i < 5; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            BodyPose last = tracker.CurrentPose;
            tracker.AddSample(Device.Head, new DevicePose(new Vec3(9f, 9f, 9f), Facing, false, 5 * Dt));
            tracker.Update(5 * Dt);
            Assert.AreEqual(1, tracker.Counters.heldTicks);
            Assert.AreEqual(last.Position(15), tracker.CurrentPose.Position(15));
        }

        [Test]
        public void ATeleportResetsTheRecurrentStateAndZeroesVelocities()
        {
            var tracker = Create(out CountingEncoder encoder, out _);
            for (int i = 0; i < 20; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            Assert.AreEqual(20f, tracker.Sampler.State[0], "the counting state saw 20 ticks");
            Assert.AreNotEqual(0f, tracker.LastCondition[ConditionLayout.HeadLinearVelocity]);
            double t = 20 * Dt;
            Feed(tracker, t, Walk(t) + new Vec3(3f, 0f, -2f));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.teleports);
            Assert.AreEqual(1f, tracker.Sampler.State[0], "state restarted from zeros at the teleport tick");
            for (int k = 0; k < 3; k++)
                Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.HeadLinearVelocity + k], "head linvel " + k);
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.LeftLinearVelocity]);
            Assert.AreEqual(Anchor(Walk(t)).x + 3f, HeadOf(tracker.CurrentPose).x, 1e-4, "the body is at the new place");
            // A normal step afterwards is not another teleport.
            Feed(tracker, t + Dt, Walk(t + Dt) + new Vec3(3f, 0f, -2f));
            tracker.Update(t + Dt);
            Assert.AreEqual(1, tracker.Counters.teleports);
        }

        [Test]
        public void AContactFootStaysPlantedWhileTheBodyWalksAndLastSampleKeepsTheNetworksOutput()
        {
            float Drift(float plantWeight, out float[] lastSample)
            {
                var tracker = Create(out _, out OracleDenoiser denoiser);
                // A standing sample whose feet the network calls planted: pelvis 0.93 m up, ankles below the hips.
                denoiser.Clean[0] = denoiser.Clean[1] = 1f;
                denoiser.Clean[5] = 0.93f;
                int la = SampleLayout.RelativePosition(6);
                denoiser.Clean[la] = -0.1f; denoiser.Clean[la + 1] = -0.75f; denoiser.Clean[la + 2] = 0.05f;
                IkSettings ik = IkSettings.Default;
                ik.footPlantWeight = plantWeight;
                tracker.SetIk(ik);
                Vec3 first = default, last = default;
                for (int i = 0; i < 10; i++)
                {
                    Feed(tracker, i * Dt, Walk(i * Dt));
                    tracker.Update(i * Dt);
                    last = tracker.CurrentPose.Position((int)Joint.LeftAnkle);
                    if (i == 0) first = last;
                }
                lastSample = tracker.LastSample.ToArray();
                Assert.That(lastSample, Is.EqualTo(denoiser.Clean), "LastSample is the network's output, unplanted");
                return new Vec3(last.x - first.x, 0f, last.z - first.z).Length;
            }
            float walked = Drift(0f, out _);
            float planted = Drift(1f, out _);
            // The body walks 0.5 m/s forward and 0.2 m/s sideways: 8.4 cm in 9 ticks.
            Assert.That(walked, Is.EqualTo(0.0838f).Within(0.01f), "without the plant the foot goes with the body");
            Assert.That(planted, Is.LessThan(1e-3f), "with weight 1 a contact foot stays where it stood");
        }

        [Test]
        public void AFutureDatedSampleIsDroppedAndTheTeleportAfterItIsDetected()
        {
            var tracker = Create();
            for (int i = 0; i < 20; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            double glitch = 19 * Dt + 60.0;
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Walk(20 * Dt), Facing, true, glitch)), "60 s ahead");
            Assert.AreEqual(1, tracker.Counters.droppedAhead);
            for (int i = 20; i < 25; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            Assert.AreEqual(0, tracker.Counters.droppedOutOfOrder, "later samples are not late arrivals");
            double t = 25 * Dt;
            Feed(tracker, t, Walk(t) + new Vec3(50f, 0f, 0f));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.teleports, "the 50 m jump is a teleport");
            Assert.AreEqual(Anchor(Walk(t)).x + 50f, HeadOf(tracker.CurrentPose).x, 1e-3, "the body is at the new place");
            Assert.AreEqual(1, tracker.Counters.droppedAhead);
        }

        [Test]
        public void AClockThatReallyJumpsIsFollowedAfterItIsConfirmed()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            // The app was paused for 30 s: every device resumes 30 s later.
            const int resume = 9 + 30 * 60;
            for (int k = 0; k < 6; k++)
            {
                double t = (resume + k) / 60.0;
                bool accepted = tracker.AddSample(Device.Head, new DevicePose(Walk(t), Facing, true, t));
                Assert.AreEqual(k >= BodyTracker.FutureConfirmSamples - 1, accepted, "head sample " + k);
                tracker.AddSample(Device.LeftController, new DevicePose(Walk(t) + new Vec3(-0.3f, -0.4f, 0.2f), Quat.Identity, true, t));
                tracker.AddSample(Device.RightController, new DevicePose(Walk(t) + new Vec3(0.3f, -0.4f, 0.2f), Quat.Identity, true, t));
                tracker.Update(t);
            }
            Assert.AreEqual(3 * (BodyTracker.FutureConfirmSamples - 1), tracker.Counters.droppedAhead,
                "each device loses the samples before the jump was confirmed, the controllers follow the head");
            double last = (resume + 5) / 60.0;
            Assert.AreEqual(last, tracker.CurrentTime, 1e-6);
            Assert.AreEqual(Anchor(Walk(last)).x, HeadOf(tracker.CurrentPose).x, 1e-4, "ticks follow the new clock");
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.LeftMask]);
        }

        [Test]
        public void ImpossiblePositionsAndTimestampsAreDroppedLikeNonFiniteOnes()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            double t = 10 * Dt;
            Feed(tracker, t, Walk(t), leftOn: false);
            Assert.IsFalse(tracker.AddSample(Device.LeftController, new DevicePose(new Vec3(1e30f, 0f, 0f), Quat.Identity, true, t)));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.droppedOutOfRange);
            Assert.AreEqual(0f, tracker.LastCondition[ConditionLayout.LeftMask], "untracked at the tick of the bad sample");
            t = 11 * Dt;
            Feed(tracker, t, Walk(t));
            tracker.Update(t);
            Assert.AreEqual(1f, tracker.LastCondition[ConditionLayout.LeftMask], "tracked again at the next tick");

            // Just inside the bound is a (far) place, not corruption; just outside it is dropped.
            float bound = BodyTracker.MaxPositionMagnitude;
            Assert.IsTrue(tracker.AddSample(Device.RightController, new DevicePose(new Vec3(0f, 0f, 0.99f * bound), Quat.Identity, true, 12 * Dt)));
            Assert.IsFalse(tracker.AddSample(Device.RightController, new DevicePose(new Vec3(0f, -1.01f * bound, 0f), Quat.Identity, true, 12.5 * Dt)));
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Walk(t), Facing, true, 1e300)));
            Assert.IsFalse(tracker.AddSample(Device.Head, new DevicePose(Walk(t), Facing, true, -1e300)));
            Assert.AreEqual(4, tracker.Counters.droppedOutOfRange);
            Assert.AreEqual(0, tracker.Counters.droppedNonFinite);

            BodyPose before = tracker.CurrentPose;
            t = 12 * Dt;
            tracker.AddSample(Device.Head, new DevicePose(new Vec3(2e4f, 1.6f, 0f), Facing, true, t));
            tracker.Update(t);
            Assert.AreEqual(1, tracker.Counters.heldTicks, "a head beyond the bound holds the pose");
            Assert.AreEqual(before.Position(0), tracker.CurrentPose.Position(0));
            Assert.AreEqual(0, tracker.Counters.teleports, "a corrupt position is no teleport");
            AssertFinite(tracker.CurrentPose);
        }

        [Test]
        public void SmallJumpsAreNotTeleports()
        {
            var tracker = Create();
            for (int i = 0; i < 10; i++) { double t = i * Dt; Feed(tracker, t, Walk(t) + new Vec3(i % 2 == 0 ? 0.45f : -0.45f, 0, 0)); tracker.Update(t); }
            Assert.AreEqual(0, tracker.Counters.teleports);
        }

        [Test]
        public void AModelWhoseSizesDoNotMatchIsRefused()
        {
            var settings = BodyTrackerSettings.Default;
            Assert.Throws<ArgumentException>(() => new BodyTracker(new CountingEncoder { InputSize = 70 }, new OracleDenoiser(), MotionModelInfo.Identity(125), settings));
            Assert.Throws<ArgumentException>(() => new BodyTracker(new CountingEncoder(), new OracleDenoiser { SampleSize = 124 }, MotionModelInfo.Identity(125), settings));
            Assert.Throws<ArgumentException>(() => new BodyTracker(new CountingEncoder(), new OracleDenoiser { ConditionSize = 9 }, MotionModelInfo.Identity(125), settings));
        }

        [Test]
        public void SampleInterpolatesBetweenTicksAndKeepsBoneLengths()
        {
            var tracker = Create();
            Assert.IsFalse(tracker.Sample(0.0, ref Scratch()), "no pose before the first tick");
            for (int i = 0; i < 4; i++) { Feed(tracker, i * Dt, Walk(i * Dt)); tracker.Update(i * Dt); }
            var pose = new BodyPose();
            double t2 = 2 * Dt, t3 = 3 * Dt;
            Assert.IsTrue(tracker.Sample(t2 + 0.25 * Dt, ref pose));
            float expectX = Anchor(Walk(t2)).x + 0.25f * (Anchor(Walk(t3)).x - Anchor(Walk(t2)).x);
            Assert.AreEqual(expectX, HeadOf(pose).x, 1e-5);
            BodyShape shape = tracker.Settings.shape;
            for (int j = 1; j < Skeleton.JointCount; j++)
                Assert.AreEqual(shape.BoneLength(j), Vec3.Distance(pose.Position(j), pose.Position(Skeleton.Parent(j))), 1e-4, "bone " + j);
            tracker.Sample(t3 + 1.0, ref pose);
            Assert.AreEqual(tracker.CurrentPose.rootPosition, pose.rootPosition, "no extrapolation");
            tracker.Sample(0.0, ref pose);
            Assert.AreEqual(Anchor(Walk(t2)).x, HeadOf(pose).x, 1e-5, "clamped to the previous tick");
        }

        static BodyPose _scratch;
        static ref BodyPose Scratch() => ref _scratch;

        [Test]
        public void FallingFarBehindSkipsToTheNewestTick()
        {
            var tracker = Create();
            Feed(tracker, 0.0, Walk(0.0));
            tracker.Update(0.0);
            Feed(tracker, 10.0, Walk(10.0));
            int ran = tracker.Update(10.0);
            Assert.AreEqual(1, ran);
            Assert.AreEqual(599, tracker.Counters.skippedTicks);
            Assert.AreEqual(10.0, tracker.CurrentTime, 1e-9);
        }

        [Test]
        public void AWildUpdateTimeNeitherHangsNorOverflows()
        {
            var tracker = Create();
            Feed(tracker, 0.0, Walk(0.0));
            tracker.Update(0.0);
            Assert.AreEqual(0, tracker.Update(1e300), "beyond any representable tick: ignored");
            Assert.AreEqual(0, tracker.Update(double.PositiveInfinity));
            Assert.AreEqual(0, tracker.Update(-5.0), "before the clock: nothing due");
            Assert.AreEqual(1, tracker.Update(1e6), "far but representable: skips to the newest tick");
            Assert.AreEqual(1e6, tracker.CurrentTime, 1e-6);
            AssertFinite(tracker.CurrentPose);
        }

        [Test]
        public void NoTickBeforeTheFirstHeadSample()
        {
            var tracker = Create();
            tracker.AddSample(Device.LeftController, new DevicePose(Vec3.Zero, Quat.Identity, true, 0.0));
            Assert.AreEqual(0, tracker.Update(1.0));
            Assert.IsFalse(tracker.HasPose);
        }

        [Test]
        public void GarbageInputNeverProducesANonFinitePose()
        {
            var tracker = Create(steps: 1);
            var rng = new Pcg32(11);
            double t = 0;
            var pose = new BodyPose();
            for (int i = 0; i < 600; i++)
            {
                t += rng.NextDouble() * 0.03 - 0.005;
                int d = (int)(rng.NextUInt() % 3);
                float Rand() => rng.NextDouble() < 0.05 ? float.NaN : (float)(rng.NextGaussian() * (rng.NextDouble() < 0.05 ? 1e4 : 1.0));
                var q = rng.NextDouble() < 0.1 ? default : new Quat(Rand(), Rand(), Rand(), Rand());
                tracker.AddSample((Device)d, new DevicePose(new Vec3(Rand(), Rand(), Rand()), q, rng.NextDouble() < 0.8, t));
                tracker.Update(t);
                tracker.Sample(t - 0.01, ref pose);
                AssertFinite(tracker.CurrentPose);
                AssertFinite(pose);
            }
            Assert.Greater(tracker.Counters.ticks, 100);
        }

        [Test]
        public void SteadyStateAllocatesNothing()
        {
            var tracker = Create(steps: 5);
            var pose = new BodyPose();
            double t = 0;
            for (int i = 0; i < 300; i++) { t = i / 90.0; Feed(tracker, t, Walk(t)); tracker.Update(t); tracker.Sample(t - Dt, ref pose); }
#if EGOMDM_DOTNET
            long before = GC.GetAllocatedBytesForCurrentThread();
            for (int i = 300; i < 1300; i++) { t = i / 90.0; Feed(tracker, t, Walk(t)); tracker.Update(t); tracker.Sample(t - Dt, ref pose); }
            Assert.Less(GC.GetAllocatedBytesForCurrentThread() - before, 1000, "under one byte per frame");
#endif
            Assert.Greater(tracker.Counters.ticks, 800);
        }
    }
}
