using BenchmarkDotNet.Attributes;
using EgoMDM.Core;

namespace EgoMDM.Benchmarks
{
    /// <summary>
    /// The analytical IK of one frame: all four limbs (model.md steps 4-5), on the default body with targets that
    /// bend every limb and move it off its rest plane, so no early-out path is measured.
    /// </summary>
    [MemoryDiagnoser]
    public class LimbIkBenchmark
    {
        BodyShape _shape;
        readonly Vec3[] _parentPosition = new Vec3[4];
        readonly Quat[] _parentParentRotation = new Quat[4];
        readonly Vec3[] _upper = new Vec3[4], _lower = new Vec3[4];
        readonly Vec3[] _midTarget = new Vec3[4], _childTarget = new Vec3[4], _pole = new Vec3[4];
        readonly LimbSettings[] _settings = new LimbSettings[4];

        [GlobalSetup]
        public void Setup()
        {
            _shape = BodyShape.Default;
            var local = new Quat[Skeleton.JointCount];
            for (int j = 0; j < local.Length; j++) local[j] = Quat.Identity;
            var pos = new Vec3[Skeleton.JointCount];
            var glob = new Quat[Skeleton.JointCount];
            ForwardKinematics.Compute(_shape, new Vec3(0f, 1f, 0f), Quat.YawRotation(0.3f), local, pos, glob);
            var ik = IkSettings.Default;
            for (int i = 0; i < 4; i++)
            {
                var limb = (Limb)i;
                int a = Skeleton.LimbParent(limb), b = Skeleton.LimbMid(limb), c = Skeleton.LimbChild(limb);
                int pa = Skeleton.Parent(a);
                _parentPosition[i] = pos[a];
                _parentParentRotation[i] = glob[pa];
                _upper[i] = _shape.Offset(b);
                _lower[i] = _shape.Offset(c);
                // Child pulled towards the parent (a bent limb), mid pushed forward (off the straight line).
                _childTarget[i] = pos[a] + (pos[c] - pos[a]) * 0.7f + new Vec3(0.05f, 0.02f, 0.1f);
                _midTarget[i] = pos[b] + new Vec3(0f, 0f, 0.08f);
                _pole[i] = Skeleton.IsArm(limb) ? glob[pa] * new Vec3(0f, 0f, -1f) : glob[0] * new Vec3(0f, 0f, 1f);
                _settings[i] = ik.Get(limb);
            }
        }

        [Benchmark(Description = "LimbIK.Solve x4 (one frame)")]
        public float FourLimbs()
        {
            float sum = 0f;
            for (int i = 0; i < 4; i++)
            {
                LimbIK.Solve(_parentPosition[i], _parentParentRotation[i], _upper[i], _lower[i], _midTarget[i],
                    _childTarget[i], _pole[i], 0.2f, -0.1f, _settings[i],
                    out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
                sum += qa.w + qb.w + mid.y + child.y;
            }
            return sum;
        }
    }
}
