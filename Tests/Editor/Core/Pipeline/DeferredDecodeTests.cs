using System;
using System.IO;
using System.Runtime.InteropServices;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// The tracker's deferred mode (decode + IK outside the tick, as the Unity runtime's Burst job does it) gives the
    /// immediate mode's poses bit for bit, on a bundled sample session, with several ticks per update and the head
    /// lost for a while.
    /// </summary>
    public class DeferredDecodeTests
    {
        /// <summary>A denoiser whose output follows its inputs, so every tick decodes to a different pose.</summary>
        sealed class WavyDenoiser : IDenoiser
        {
            public int SampleSize => 125;
            public int ConditionSize => 3;
            public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
            {
                for (int i = 0; i < SampleSize; i++)
                    clean[i] = 0.5f * MathF.Sin(1.3f * noisy[i] + 0.7f * condition[i % condition.Length] + 0.01f * step);
            }
        }

        static BodyTracker Create(BodyShape shape)
        {
            var settings = BodyTrackerSettings.For(shape);
            settings.samplingSteps = 3;
            settings.noiseSeed = 11;
            return new BodyTracker(new CountingEncoder(), new WavyDenoiser(), MotionModelInfo.Identity(125), settings);
        }

        static Session LoadSample()
        {
            string root = Path.GetFullPath(Path.Combine(GoldenFile.Directory, "..", ".."));
            string path = Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions", "dataset-2_walk-turn-left_youthful_001.egosession");
            if (!File.Exists(path)) Assert.Fail("sample session missing: " + path);
            SessionReadResult r = SessionReader.ReadFile(path);
            Assert.IsTrue(r.IsClean, string.Join("; ", r.Damage));
            return r.Session;
        }

        // By value: the copies are what the bytes are read from.
        static bool SameBytes(BodyPose x, BodyPose y) =>
            MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref x, 1)).SequenceEqual(MemoryMarshal.AsBytes(MemoryMarshal.CreateSpan(ref y, 1)));

        static void AssertSame(in BodyPose expected, in BodyPose actual, string what)
        {
            if (!SameBytes(expected, actual))
                Assert.Fail(what + ": poses differ (root " + expected.rootPosition + " vs " + actual.rootPosition + ")");
        }

        /// <summary>Replays the session, updating every <paramref name="updateEvery"/> frames; the head reads as
        /// untracked for frames in [lostFrom, lostTo).</summary>
        static void Replay(Session s, BodyTracker immediate, BodyTracker deferred, int updateEvery, int lostFrom, int lostTo,
            bool completeExplicitly, ref int comparedPoses, ref int decodedInJobs)
        {
            deferred.DeferDecode = true;
            double[] times = s.frameTimes;
            immediate.SetTickOrigin(times[0]);
            deferred.SetTickOrigin(times[0]);
            var decoded = new BodyPose[2];
            BodyPose a = default, b = default;
            int next = 0;
            for (int f = 0; f < times.Length; f++)
            {
                double t = times[f];
                while (next < s.samples.Length && s.samples[next].pose.timestamp <= t + 1e-6)
                {
                    DeviceSample d = s.samples[next++];
                    DevicePose pose = d.pose;
                    if (d.device == 0 && f >= lostFrom && f < lostTo) pose.isTracked = false;
                    bool ia = immediate.AddSample((Device)d.device, pose);
                    bool ib = deferred.AddSample((Device)d.device, pose);
                    Assert.AreEqual(ia, ib);
                }
                if (f % updateEvery != updateEvery - 1) continue;
                immediate.Update(t + 1e-7);
                deferred.Update(t + 1e-7);
                Assert.AreEqual(0, immediate.PendingDecodeCount, "immediate mode leaves nothing pending");
                if (completeExplicitly)
                {
                    int n = deferred.PendingDecodeCount;
                    for (int i = 0; i < n; i++) DecodeRequest.Decode(deferred.PendingDecode(i), ref decoded[i]);
                    deferred.CompleteDecode(decoded.AsSpan(0, n));
                    decodedInJobs += n;
                }
                else if (f + updateEvery >= times.Length) deferred.CompletePendingInline();
                else continue; // the next Update completes them
                Assert.AreEqual(immediate.HasPose, deferred.HasPose, "frame " + f);
                Assert.AreEqual(immediate.CurrentTime, deferred.CurrentTime, "frame " + f);
                AssertSame(immediate.CurrentPose, deferred.CurrentPose, "current pose at frame " + f);
                for (int k = 0; k < 3; k++)
                {
                    double display = t - (k + 0.5) / 90.0;
                    Assert.AreEqual(immediate.Sample(display, ref a), deferred.Sample(display, ref b));
                    AssertSame(a, b, "interpolated pose at frame " + f + ", " + k);
                }
                comparedPoses++;
            }
            Assert.AreEqual(immediate.Counters.ticks, deferred.Counters.ticks);
            Assert.AreEqual(immediate.Counters.heldTicks, deferred.Counters.heldTicks);
        }

        [TestCase(1, false)]
        [TestCase(3, false)]
        [TestCase(1, true)]
        [TestCase(3, true)]
        public void DeferredDecodeGivesTheImmediatePosesBitForBit(int updateEvery, bool headLost)
        {
            Session s = LoadSample();
            BodyShape shape = BodyShape.FromOffsets(s.metadata.restOffsets);
            var immediate = Create(shape);
            var deferred = Create(shape);
            int compared = 0, decoded = 0;
            Replay(s, immediate, deferred, updateEvery, headLost ? 40 : -1, headLost ? 70 : -1, true, ref compared, ref decoded);
            Assert.Greater(compared, 50);
            Assert.Greater(decoded, 50, "the requests were decoded outside the tracker");
            if (headLost) Assert.Greater(deferred.Counters.heldTicks, 0, "the head loss held poses");
            // The poses moved: a constant pose would make the comparison vacuous.
            Assert.Greater(Vec3.Distance(immediate.CurrentPose.rootPosition, BodyPose.Rest(shape, Vec3.Zero).rootPosition), 0.01f);
        }

        [Test]
        public void RequestsNobodyCompletedAreDecodedByTheNextUpdate()
        {
            Session s = LoadSample();
            BodyShape shape = BodyShape.FromOffsets(s.metadata.restOffsets);
            int compared = 0, decoded = 0;
            Replay(s, Create(shape), Create(shape), 2, 30, 45, false, ref compared, ref decoded);
            Assert.Greater(compared, 0);
            Assert.AreEqual(0, decoded);
        }

        [Test]
        public void PendingRequestsWaitForCompletionAndAShortSpanIsRefused()
        {
            var tracker = Create(BodyShape.Default);
            tracker.DeferDecode = true;
            for (int i = 0; i < 3; i++)
            {
                double t = i / 60.0;
                tracker.AddSample(Device.Head, new DevicePose(new Vec3(0f, 1.6f, 0.01f * i), Quat.Identity, true, t));
            }
            Assert.AreEqual(3, tracker.Update(2 / 60.0 + 1e-7));
            Assert.AreEqual(2, tracker.PendingDecodeCount, "only the last two ticks of an update are kept");
            Assert.IsFalse(tracker.HasPose, "no pose before completion");
            Assert.AreEqual(2 / 60.0, tracker.PendingDecode(1).head.timestamp, 1e-9);
            Assert.Throws<ArgumentException>(() => tracker.CompleteDecode(new BodyPose[1]));
            Assert.Throws<ArgumentOutOfRangeException>(() => tracker.PendingDecode(2));
            Assert.AreEqual(2, tracker.PendingDecodeCount, "a refused completion changes nothing");
            var poses = new BodyPose[2];
            DecodeRequest.Decode(tracker.PendingDecode(0), ref poses[0]);
            DecodeRequest.Decode(tracker.PendingDecode(1), ref poses[1]);
            tracker.CompleteDecode(poses);
            Assert.IsTrue(tracker.HasPose);
            Assert.AreEqual(0, tracker.PendingDecodeCount);
            AssertSame(poses[1], tracker.CurrentPose, "the newest tick's pose is current");
        }

        [Test]
        public void SwitchingModesOrResettingLosesNoPendingPoseAndKeepsNoStaleOne()
        {
            var immediate = Create(BodyShape.Default);
            var deferred = Create(BodyShape.Default);
            deferred.DeferDecode = true;
            for (int i = 0; i < 4; i++)
            {
                double t = i / 60.0;
                var head = new DevicePose(new Vec3(0.02f * i, 1.6f, 0.03f * i), Quat.YawRotation(0.1f * i), true, t);
                immediate.AddSample(Device.Head, head);
                deferred.AddSample(Device.Head, head);
            }
            immediate.Update(3 / 60.0 + 1e-7);
            deferred.Update(3 / 60.0 + 1e-7);
            Assert.AreEqual(2, deferred.PendingDecodeCount);
            deferred.DeferDecode = false; // completes the pending ticks first
            Assert.AreEqual(0, deferred.PendingDecodeCount);
            AssertSame(immediate.CurrentPose, deferred.CurrentPose, "after switching to immediate");
            deferred.DeferDecode = true;
            deferred.AddSample(Device.Head, new DevicePose(new Vec3(0f, 1.6f, 0.2f), Quat.Identity, true, 4 / 60.0));
            deferred.Update(4 / 60.0 + 1e-7);
            Assert.AreEqual(1, deferred.PendingDecodeCount);
            deferred.Reset();
            Assert.AreEqual(0, deferred.PendingDecodeCount, "a new session drops the old session's requests");
            Assert.IsFalse(deferred.HasPose);
        }

        [Test]
        public void DecodeRequestAndBodyPoseHoldNoReferences()
        {
            // NativeArray<T> and Burst jobs take only unmanaged structs.
            Assert.IsFalse(System.Runtime.CompilerServices.RuntimeHelpers.IsReferenceOrContainsReferences<DecodeRequest>());
            Assert.IsFalse(System.Runtime.CompilerServices.RuntimeHelpers.IsReferenceOrContainsReferences<BodyPose>());
            Assert.GreaterOrEqual(Marshal.SizeOf<DecodeRequest>(), DecodeRequest.SampleSize * sizeof(float), "the sample is stored inline");
        }

        [Test]
        public void DecodeRequestDecodesLikeThePoseDecoder()
        {
            var request = new DecodeRequest();
            var x0 = new float[125];
            for (int i = 0; i < x0.Length; i++) x0[i] = 0.2f * MathF.Cos(0.37f * i);
            x0[9] = float.NaN;
            request.SetSample(x0);
            request.frame = CanonicalFrame.FromHmd(new Vec3(0.1f, 1.7f, -0.3f), Quat.YawRotation(0.4f));
            request.head = new DevicePose(new Vec3(0.1f, 1.7f, -0.3f), Quat.YawRotation(0.4f), true, 0.0);
            request.left = new DevicePose(new Vec3(-0.2f, 1.2f, 0f), Quat.Identity, true, 0.0);
            request.right = new DevicePose(new Vec3(0.3f, 1.1f, 0f), Quat.Identity, false, 0.0);
            request.shape = BodyShape.Default;
            request.ik = IkSettings.Default;
            BodyPose viaRequest = default, direct = default;
            DecodeRequest.Decode(request, ref viaRequest);
            PoseDecoder.Decode(x0, request.frame, request.head, request.left, request.right, request.shape, request.ik, ref direct);
            AssertSame(direct, viaRequest, "decode of a request");
            Assert.AreEqual(0.2f * MathF.Cos(0.37f * 124), request.Sample(124));
        }
    }
}
