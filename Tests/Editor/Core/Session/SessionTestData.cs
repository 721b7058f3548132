using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Session contents shared with Training~/tests/test_session.py: every number is a dyadic fraction (exact in
    /// float32 and float64), so both languages build the very same values from these formulas.
    /// </summary>
    public static class SessionTestData
    {
        public const int GoldenSamplesPerChunk = 4, GoldenFramesPerChunk = 2;
        public const string PythonGoldenName = "python_written.egosession";
        public const string CSharpLiveName = "csharp_live.egosession";

        public static SessionMetadata GoldenMetadata()
        {
            var m = SessionMetadata.ForHeadAndControllers(72f);
            m.devices[0] = new SessionDeviceInfo("HMD \u00f6", 72f);
            m.creationTimeUnix = 1700000000.5;
            m.userHeight = 1.75f;
            m.bodyFrameRate = 60f;
            m.restOffsets = new Vec3[SessionFormat.JointCount];
            for (int j = 1; j < SessionFormat.JointCount; j++) m.restOffsets[j] = new Vec3(j / 32f, -j / 64f, 0f);
            m.modelHash = "sha256:00ff";
            m.tags.Add(new KeyValuePair<string, string>("subject", "golden"));
            m.tags.Add(new KeyValuePair<string, string>("note", "Gr\u00fc\u00dfe \u2713"));
            return m;
        }

        public static DeviceSample Sample(int i) => new DeviceSample(i % 3, new DevicePose(
            new Vec3(i / 8f, 1f + i / 16f, -i / 32f),
            i % 2 == 0 ? Quat.Identity : new Quat(0.5f, -0.5f, 0.5f, 0.5f),
            i % 4 != 3,
            i / 64.0));

        public static double FrameTime(int f) => f / 60.0;
        public static Vec3 FrameRoot(int f) => new Vec3(f / 4f, 0.875f, f / 8f);
        public static Vec3 FrameJoint(int f, int j) => new Vec3(j / 16f, f / 2f + j / 32f, -j / 64f);
        public static Quat FrameRotation(int f, int j) => (j + f) % 2 == 0 ? Quat.Identity : new Quat(0.5f, 0.5f, -0.5f, 0.5f);

        /// <summary>10 samples and 3 frames; with chunks of 4 samples and 2 frames: META, DEVS x3, BODY x2, END.</summary>
        public static Session GoldenSession(int sampleCount = 10, int frameCount = 3)
        {
            var s = new Session { metadata = GoldenMetadata(), samples = new DeviceSample[sampleCount] };
            for (int i = 0; i < sampleCount; i++) s.samples[i] = Sample(i);
            int J = SessionFormat.JointCount;
            var times = new double[frameCount];
            var roots = new Vec3[frameCount];
            var joints = new Vec3[frameCount * J];
            var rots = new Quat[frameCount * J];
            for (int f = 0; f < frameCount; f++)
            {
                times[f] = FrameTime(f);
                roots[f] = FrameRoot(f);
                for (int j = 0; j < J; j++)
                {
                    joints[f * J + j] = FrameJoint(f, j);
                    rots[f * J + j] = FrameRotation(f, j);
                }
            }
            s.SetGroundTruth(times, roots, joints, rots);
            return s;
        }

        /// <summary>
        /// A live recording as an app makes it, cut off by a crash: 12 samples and 4 frames appended interleaved
        /// (chunks of 5 samples, 2 frames), a Flush after sample 6, then the last 10 bytes (inside END) lost.
        /// </summary>
        public static byte[] CrashedLiveRecording()
        {
            var ms = new MemoryStream();
            var w = new SessionWriter(ms, GoldenMetadata(), 5, 2, leaveOpen: true);
            var joints = new Vec3[SessionFormat.JointCount];
            var rots = new Quat[SessionFormat.JointCount];
            int frame = 0;
            for (int i = 0; i < 12; i++)
            {
                DeviceSample s = Sample(i);
                w.AppendSample(s.device, s.pose);
                if (i % 3 == 2)
                {
                    for (int j = 0; j < joints.Length; j++) { joints[j] = FrameJoint(frame, j); rots[j] = FrameRotation(frame, j); }
                    w.AppendFrame(FrameTime(frame), FrameRoot(frame), joints, rots);
                    frame++;
                }
                if (i == 6) w.Flush();
            }
            w.Finish();
            byte[] full = ms.ToArray();
            var cut = new byte[full.Length - 10];
            System.Array.Copy(full, cut, cut.Length);
            return cut;
        }
    }
}
