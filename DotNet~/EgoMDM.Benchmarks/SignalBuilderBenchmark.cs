using System;
using BenchmarkDotNet.Attributes;
using EgoMDM.Core;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// Building one tick's 69-float condition (signals.md) from three device poses, velocities included: the
    /// builder has a previous tick, as in steady state. Poses cycle through a short walk with turning head and
    /// swinging controllers, one of them losing tracking now and then.
    /// </summary>
    [MemoryDiagnoser]
    public class SignalBuilderBenchmark
    {
        const int Frames = 64;
        readonly DevicePose[] _head = new DevicePose[Frames];
        readonly DevicePose[] _left = new DevicePose[Frames];
        readonly DevicePose[] _right = new DevicePose[Frames];
        readonly float[] _body = new float[BodyShape.ConditionFeatureCount];
        readonly float[] _cond = new float[ConditionLayout.Size];
        SignalBuilder _builder;
        int _frame;

        [GlobalSetup]
        public void Setup()
        {
            BodyShape.Default.WriteConditionFeatures(_body);
            for (int t = 0; t < Frames; t++)
            {
                double time = t / 60.0;
                float s = (float)Math.Sin(2.0 * Math.PI * time);
                var walk = new Vec3(0.2f * t / Frames, 0f, 1.2f * t / Frames);
                _head[t] = new DevicePose(walk + new Vec3(0f, 1.6f, 0f),
                    Quat.YawRotation(0.5f * s) * Quat.AxisAngle(Vec3.UnitX, 0.2f), true, time);
                _left[t] = new DevicePose(walk + new Vec3(-0.25f, 1.0f + 0.1f * s, 0.1f * s),
                    Quat.AxisAngle(Vec3.UnitZ, 0.3f * s), true, time);
                _right[t] = new DevicePose(walk + new Vec3(0.25f, 1.0f - 0.1f * s, -0.1f * s),
                    Quat.AxisAngle(Vec3.UnitZ, -0.3f * s), t % 16 < 12, time);
            }
            _builder.Build(_head[0], _left[0], _right[0], _body, _cond, out _);
        }

        [Benchmark(Description = "SignalBuilder.Build (one frame)")]
        public float OneFrame()
        {
            int t = _frame = (_frame + 1) & (Frames - 1);
            _builder.Build(_head[t], _left[t], _right[t], _body, _cond, out CanonicalFrame frame);
            return _cond[0] + frame.yaw;
        }
    }
}
