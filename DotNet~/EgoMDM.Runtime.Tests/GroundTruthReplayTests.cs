using System;
using System.IO;
using EgoMDM.Cli;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The pipeline around the networks, checked end to end on the bundled sessions: an oracle that answers every
    /// tick with the ground truth encoded as a sample must get the ground truth back, which holds only if ticks,
    /// frame times, canonical frames, masks, decoding and IK all line up.
    /// </summary>
    public class GroundTruthReplayTests
    {
        /// <summary>Encoder + denoiser that know the session: tick k's clean sample is frame k's truth.</summary>
        sealed class TruthOracle : IRecurrentEncoder, IDenoiser
        {
            readonly Session _s;
            readonly BodyShape _shape;
            readonly DevicePose[] _head, _left, _right;
            int _tick = -1;
            public TruthOracle(Session s, BodyShape shape)
            {
                _s = s; _shape = shape;
                _head = s.SamplesOf(0); _left = s.SamplesOf(1); _right = s.SamplesOf(2);
            }
            public int InputSize => ConditionLayout.Size;
            public int StateSize => 1;
            public int ContextSize => 1;
            public int SampleSize => SampleLayout.Size;
            int IDenoiser.ConditionSize => 1;
            public void Step(ReadOnlySpan<float> input, ReadOnlySpan<float> state, Span<float> nextState, Span<float> context)
            {
                _tick++;
                nextState[0] = 0f; context[0] = 0f;
            }
            public void Denoise(ReadOnlySpan<float> noisy, int step, ReadOnlySpan<float> condition, Span<float> clean)
            {
                int f = Math.Min(_tick, _s.FrameCount - 1);
                DevicePose head = At(_head, _s.frameTimes[f]);
                CanonicalFrame frame = CanonicalFrame.FromHmd(head.position, head.rotation);
                Span<float> contacts = stackalloc float[4];
                SampleEncoder.Encode(_s.LocalRotationsOf(f), _s.rootPositions[f], _shape, frame,
                    At(_left, _s.frameTimes[f]), At(_right, _s.frameTimes[f]), contacts, clean);
            }
            static DevicePose At(DevicePose[] samples, double t)
            {
                foreach (DevicePose p in samples) if (Math.Abs(p.timestamp - t) < 1e-6) return p;
                throw new InvalidOperationException("the oracle needs a sample at every frame time (60 Hz sessions)");
            }
        }

        static string[] Sessions()
        {
            string dir = BundledModel.SampleSessions;
            if (!Directory.Exists(dir)) return new string[0];
            string[] files = Directory.GetFiles(dir, "*.egosession");
            Array.Sort(files, StringComparer.Ordinal);
            return files;
        }

        [TestCaseSource(nameof(Sessions))]
        public void AnOracleGetsTheGroundTruthBack(string path)
        {
            Session s = SessionReader.ReadFile(path).Session;
            Assume.That(s.HasGroundTruth, "session without ground truth");
            BodyShape shape = SessionReconstructor.ShapeOf(s);
            var oracle = new TruthOracle(s, shape);
            var settings = BodyTrackerSettings.For(shape);
            settings.samplingSteps = 5;
            var tracker = new BodyTracker(oracle, oracle, MotionModelInfo.Identity(125), settings);
            var metrics = new MetricAccumulator();
            Reconstruction rec = SessionReconstructor.Run("oracle", s, tracker, MaskingMode.None, 1, metrics);
            MetricResults m = metrics.Result();
            TestContext.WriteLine(FormattableString.Invariant($"{Path.GetFileName(path)}: MPJPE {m.mpjpe:0.0000} HPE {m.hpe:0.0000} MPJVE {m.mpjve:0.0000} cm"));
            Assert.AreEqual(s.FrameCount, rec.Frames);
            Assert.AreEqual(s.FrameCount, m.frames);
            Assert.AreEqual(0, rec.Counters.heldTicks + rec.Counters.teleports + rec.Counters.droppedOutOfOrder);
            Assert.Less(m.mpjpe, 0.05, "cm: the truth comes back through ticks, frames, decoding and IK");
            Assert.Less(m.hpe, 0.05);
            Assert.Less(m.mpjve, 1.0, "cm/s; a tick off by one frame costs centimetres");
        }
    }
}
