using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// A recorded session in memory: metadata, every device sample in recording order, and the optional
    /// ground-truth body frames stored flat (frame f's joints at [f * 22, f * 22 + 22)).
    /// </summary>
    public sealed class Session
    {
        public SessionMetadata metadata = SessionMetadata.ForHeadAndControllers(0f);
        public DeviceSample[] samples = Array.Empty<DeviceSample>();

        public double[] frameTimes = Array.Empty<double>();
        public Vec3[] rootPositions = Array.Empty<Vec3>();
        /// <summary>Global joint positions, FrameCount * 22.</summary>
        public Vec3[] jointPositions = Array.Empty<Vec3>();
        /// <summary>Local rotations (entry 0 of a frame is the root's global rotation), FrameCount * 22.</summary>
        public Quat[] localRotations = Array.Empty<Quat>();

        public int FrameCount => frameTimes.Length;
        public bool HasGroundTruth => frameTimes.Length > 0;

        public ReadOnlySpan<Vec3> JointPositionsOf(int frame) =>
            new ReadOnlySpan<Vec3>(jointPositions, frame * SessionFormat.JointCount, SessionFormat.JointCount);

        public ReadOnlySpan<Quat> LocalRotationsOf(int frame) =>
            new ReadOnlySpan<Quat>(localRotations, frame * SessionFormat.JointCount, SessionFormat.JointCount);

        public int SampleCountOf(int device)
        {
            int n = 0;
            for (int i = 0; i < samples.Length; i++)
                if (samples[i].device == device) n++;
            return n;
        }

        /// <summary>The samples of one device in recording order: the stream a resampler consumes.</summary>
        public DevicePose[] SamplesOf(int device)
        {
            var poses = new DevicePose[SampleCountOf(device)];
            int k = 0;
            for (int i = 0; i < samples.Length; i++)
                if (samples[i].device == device) poses[k++] = samples[i].pose;
            return poses;
        }

        /// <summary>Replaces the ground truth with the given frames (copied; all arrays per frame, 22 per frame).</summary>
        public void SetGroundTruth(double[] times, Vec3[] roots, Vec3[] joints, Quat[] rotations)
        {
            int n = times.Length, j = SessionFormat.JointCount;
            if (roots.Length != n || joints.Length != n * j || rotations.Length != n * j)
                throw new ArgumentException("ground truth arrays disagree on the frame count");
            frameTimes = (double[])times.Clone();
            rootPositions = (Vec3[])roots.Clone();
            jointPositions = (Vec3[])joints.Clone();
            localRotations = (Quat[])rotations.Clone();
        }

        internal void SetGroundTruth(List<double> times, List<Vec3> roots, List<Vec3> joints, List<Quat> rotations)
        {
            frameTimes = times.ToArray();
            rootPositions = roots.ToArray();
            jointPositions = joints.ToArray();
            localRotations = rotations.ToArray();
        }
    }
}
