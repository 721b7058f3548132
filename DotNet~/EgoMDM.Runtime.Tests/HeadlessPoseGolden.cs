using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;
using EgoMDM.Core;
using EgoMDM.Onnx;
using EgoMDM.Tests.Runtime;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Writes Tests/Golden/headless_poses.txt: the headless pipeline (the core's <see cref="BodyTracker"/> on ONNX
    /// Runtime with the bundled model) playing the start of a bundled session the way the play-mode test
    /// Tests/Runtime/HeadlessParityTests.cs plays it through the body prefab, so that test can hold the Unity runtime
    /// (Sentis, the Burst decode, the humanoid) to the headless poses.
    /// <para>The schedule, shared with the play-mode test through the file itself: session times shifted by
    /// <see cref="TimeOffset"/>; evaluations at every distinct sample time from the moment every device has reported
    /// once; at each, every device's newest sample not yet fed (head, left, right), <c>Update(t)</c> and the display
    /// pose <c>Sample(t - displayDelay)</c>, which is the prefab's <c>currentPose</c>. The prefab's controllers are
    /// grip poses moved to the wrist by <see cref="GripToWrist"/>; the play-mode test feeds the inverse of the
    /// session's controller samples, so the tracker sees the session's own samples, which is what is fed here.</para>
    /// <para>The settings are read from the prefab's YAML (<see cref="PrefabSettings"/>), so a change to the prefab's
    /// defaults makes the committed file stale and its test fail.</para>
    /// </summary>
    static class HeadlessPoseGolden
    {
        public const string FileName = "headless_poses.txt";
        public const string SessionFile = "dataset-2_walk-turn-left_youthful_001.egosession";
        /// <summary>Sessions start at t = 0, which the Input System takes for "never updated" (SessionPlaybackTests).</summary>
        public const double TimeOffset = 10.0;
        /// <summary>Evaluations kept in the file: the first ones of the session, which is played from its start.</summary>
        public const int Frames = 150;
        public const string PrefabPath = "Runtime/Prefabs/EgoMDM Body.prefab";
        /// <summary>Set to 1 to rewrite the committed file from the current code and model.</summary>
        public const string WriteVariable = "EGOMDM_WRITE_GOLDEN";

        public static string CommittedPath => Path.Combine(EgoMDM.Tests.GoldenFile.Directory, FileName);

        /// <summary>The poses of the schedule, and what the header names.</summary>
        public sealed class Run
        {
            public ModelManifest manifest;
            public PrefabSettings prefab;
            public double[] times;   // devices' clock (session time + TimeOffset)
            public Vec3[] joints;    // Frames x 22, tracking space
        }

        /// <summary>The file's whole text, generated now.</summary>
        public static string Generate() => Format(Play());

        /// <summary>
        /// Plays the schedule. <paramref name="wrap"/> may stand in front of the ONNX Runtime model (the rounding
        /// sensitivity test); null plays the model itself.
        /// </summary>
        public static Run Play(Func<OnnxMotionModel, (IRecurrentEncoder, IDenoiser)> wrap = null)
        {
            string root = BundledModel.PackageRoot;
            string modelFolder = BundledModel.ModelFolder();
            var run = new Run
            {
                manifest = ModelManifest.Parse(File.ReadAllText(Path.Combine(modelFolder, ModelManifest.FileName))),
                prefab = PrefabSettings.Read(Path.Combine(root, PrefabPath)),
            };
            Session session = SessionReader.ReadFile(Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions", SessionFile)).Session;
            DeviceSample[] samples = SortedSamples(session, TimeOffset);
            List<double> times = PlaybackSchedule.StepTimes(samples, Frames);
            if (times.Count < Frames) throw new InvalidOperationException($"{SessionFile} has {times.Count} evaluation times, fewer than {Frames}");
            run.times = times.ToArray();

            using OnnxMotionModel model = OnnxMotionModel.Load(modelFolder);
            (IRecurrentEncoder encoder, IDenoiser denoiser) = wrap != null ? wrap(model) : (model, model);
            var tracker = new BodyTracker(encoder, denoiser, model.Info, run.prefab.trackerSettings);
            run.joints = new Vec3[Frames * Skeleton.JointCount];
            var display = new BodyPose();
            var newest = new int[DevicePose.DeviceCount];
            var fed = new int[DevicePose.DeviceCount];
            for (int d = 0; d < fed.Length; d++) newest[d] = fed[d] = -1;
            int next = 0;
            for (int f = 0; f < Frames; f++)
            {
                double t = times[f];
                for (; next < samples.Length && samples[next].pose.timestamp <= t; next++) newest[samples[next].device] = next;
                // A device reports its newest sample; one the tracker was already given is not fed again.
                for (int d = 0; d < DevicePose.DeviceCount; d++)
                {
                    if (newest[d] < 0 || newest[d] == fed[d]) continue;
                    DevicePose pose = samples[newest[d]].pose;
                    // The Unity side's gatherer holds an untracked device's last position where this feeds the
                    // session's: the range must be fully tracked for the two to see the same samples.
                    if (!pose.isTracked) throw new InvalidOperationException($"{SessionFile}: device {d} untracked at {pose.timestamp - TimeOffset} s; pick a tracked range");
                    tracker.AddSample((Device)d, pose);
                    fed[d] = newest[d];
                }
                tracker.Update(t);
                if (!tracker.Sample(t - run.prefab.displayDelay, ref display))
                    throw new InvalidOperationException($"no pose at evaluation {f} (t = {t}): the session's start does not track");
                display.CopyPositions(run.joints.AsSpan(f * Skeleton.JointCount, Skeleton.JointCount));
            }
            return run;
        }

        public static string Format(Run run)
        {
            ModelManifest manifest = run.manifest;
            PrefabSettings prefab = run.prefab;
            double[] times = run.times;
            Vec3[] joints = run.joints;
            var text = new StringBuilder();
            text.Append("# Headless poses (DotNet~/EgoMDM.Runtime.Tests/HeadlessPoseGolden.cs); regenerate with\n");
            text.Append("# EGOMDM_WRITE_GOLDEN=1 dotnet test DotNet~/EgoMDM.Runtime.Tests --filter HeadlessPoseGolden, do not edit.\n");
            text.Append("# The core BodyTracker on ONNX Runtime with the bundled model, playing the start of a bundled session\n");
            text.Append("# as Tests/Runtime/HeadlessParityTests.cs plays it through the body prefab: session times + time_offset;\n");
            text.Append("# an evaluation at every distinct sample time from the first at which every device has reported\n");
            text.Append("# (times, session seconds before the offset); at each, every device's newest new sample (the session's\n");
            text.Append("# controller frames, what the prefab's grip-to-wrist gives for the grip poses the test feeds), Update(t)\n");
            text.Append("# and joints_<i> = Sample(t - display_delay) (the prefab's currentPose), 22 joints x xyz, tracking space.\n");
            text.Append("# session: ").Append(SessionFile).Append('\n');
            text.Append("# range: the first ").Append(Frames.ToString(CultureInfo.InvariantCulture)).Append(" evaluations, session seconds ")
                .Append((times[0] - TimeOffset).ToString("0.000", CultureInfo.InvariantCulture)).Append(" to ")
                .Append((times[Frames - 1] - TimeOffset).ToString("0.000", CultureInfo.InvariantCulture)).Append(", the session played from its start\n");
            text.Append("# encoder_sha256: ").Append(manifest.EncoderSha256).Append('\n');
            text.Append("# denoiser_sha256: ").Append(manifest.DenoiserSha256).Append('\n');
            text.Append("# settings (").Append(PrefabPath).Append("): ").Append(prefab.Describe()).Append('\n');
            text.Append("frames: ").Append(Frames.ToString(CultureInfo.InvariantCulture)).Append('\n');
            text.Append("time_offset: ").Append(Number(TimeOffset)).Append('\n');
            text.Append("display_delay: ").Append(Number(prefab.displayDelay)).Append('\n');
            text.Append("times:");
            for (int f = 0; f < Frames; f++) text.Append(' ').Append(Number(times[f] - TimeOffset));
            text.Append('\n');
            for (int f = 0; f < Frames; f++)
            {
                text.Append("joints_").Append(f.ToString(CultureInfo.InvariantCulture)).Append(':');
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    Vec3 p = joints[f * Skeleton.JointCount + j];
                    text.Append(' ').Append(Number(p.x)).Append(' ').Append(Number(p.y)).Append(' ').Append(Number(p.z));
                }
                text.Append('\n');
            }
            return text.ToString();
        }

        /// <summary>Shortest round-trip decimals: a float as a float (the file stays small), a time as a double.</summary>
        static string Number(float v) => v.ToString("R", CultureInfo.InvariantCulture);
        static string Number(double v) => v.ToString("R", CultureInfo.InvariantCulture);

        /// <summary>The session's head and controller samples sorted by time (stable), shifted by <paramref name="offset"/>,
        /// as the play-mode test's SessionDeviceSource.SortedSamples sorts them (without the grip inverse).</summary>
        public static DeviceSample[] SortedSamples(Session session, double offset)
        {
            var indexed = new List<KeyValuePair<int, DeviceSample>>(session.samples.Length);
            for (int i = 0; i < session.samples.Length; i++)
            {
                DeviceSample s = session.samples[i];
                if (s.device < 0 || s.device >= DevicePose.DeviceCount) continue;
                s.pose.timestamp += offset;
                indexed.Add(new KeyValuePair<int, DeviceSample>(i, s));
            }
            indexed.Sort((a, b) =>
            {
                int c = a.Value.pose.timestamp.CompareTo(b.Value.pose.timestamp);
                return c != 0 ? c : a.Key.CompareTo(b.Key);
            });
            var sorted = new DeviceSample[indexed.Count];
            for (int i = 0; i < sorted.Length; i++) sorted[i] = indexed[i].Value;
            return sorted;
        }
    }
}
