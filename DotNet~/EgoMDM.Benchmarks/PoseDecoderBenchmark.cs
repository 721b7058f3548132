using BenchmarkDotNet.Attributes;
using EgoMDM.Core;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// Decoding one frame (model.md steps 1-6: torso FK, limb targets, the four-limb IK, FK of the result) from a
    /// sample encoded from a bent, turned pose, with one controller tracked and one masked.
    /// </summary>
    [MemoryDiagnoser]
    public class PoseDecoderBenchmark
    {
        readonly float[] _x0 = new float[SampleLayout.Size];
        BodyShape _shape;
        IkSettings _settings;
        CanonicalFrame _frame;
        DevicePose _left, _right;
        BodyPose _pose;

        [GlobalSetup]
        public void Setup()
        {
            _shape = BodyShape.Default;
            _settings = IkSettings.Default;
            var local = new Quat[Skeleton.JointCount];
            for (int j = 0; j < local.Length; j++) local[j] = Quat.Identity;
            local[0] = Quat.YawRotation(0.4f);
            local[16] = Quat.AxisAngle(Vec3.UnitZ, -1.1f);
            local[17] = Quat.AxisAngle(Vec3.UnitZ, 1.0f);
            local[18] = Quat.AxisAngle(Vec3.UnitY, 0.8f);
            local[19] = Quat.AxisAngle(Vec3.UnitY, -0.7f);
            local[1] = Quat.AxisAngle(Vec3.UnitX, -0.4f);
            local[4] = Quat.AxisAngle(Vec3.UnitX, 0.6f);
            local[2] = Quat.AxisAngle(Vec3.UnitX, 0.2f);
            local[5] = Quat.AxisAngle(Vec3.UnitX, 0.3f);
            var root = new Vec3(0.3f, 0.95f, -0.2f);
            _frame = new CanonicalFrame(new Vec3(0.3f, 0f, -0.15f), 0.45f);
            _left = new DevicePose(new Vec3(0.0f, 1.0f, 0.1f), Quat.AxisAngle(Vec3.UnitZ, 0.3f), true, 0.0);
            _right = new DevicePose(new Vec3(0.6f, 1.1f, 0.0f), Quat.AxisAngle(Vec3.UnitX, 0.2f), false, 0.0);
            SampleEncoder.Encode(local, root, _shape, _frame, _left, _right, new float[] { 1f, 0f, 1f, 0f }, _x0);
        }

        [Benchmark(Description = "PoseDecoder.Decode (one frame, IK incl.)")]
        public float OneFrame()
        {
            PoseDecoder.Decode(_x0, _frame, _left, _right, _shape, _settings, ref _pose);
            return _pose.Position(20).y;
        }
    }
}
