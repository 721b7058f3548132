using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class LimbIKTests
    {
        static Vec3 RandomVec(Random rng, float scale) =>
            new Vec3((float)(rng.NextDouble() * 2 - 1) * scale, (float)(rng.NextDouble() * 2 - 1) * scale, (float)(rng.NextDouble() * 2 - 1) * scale);

        struct Case
        {
            public Vec3 pa, ob, oc, mid, child, pole;
            public Quat gpp;
            public float ta, tb;
        }

        static Case RandomReachableCase(Random rng)
        {
            var c = new Case();
            c.pa = RandomVec(rng, 1f);
            c.gpp = MathTestUtil.RandomQuat(rng);
            // Arbitrary (non-axis) rest offsets make the test independent of the body table.
            c.ob = MathTestUtil.RandomUnit(rng) * (float)(0.2 + 0.3 * rng.NextDouble());
            c.oc = MathTestUtil.RandomUnit(rng) * (float)(0.2 + 0.3 * rng.NextDouble());
            float lu = c.ob.Length, ll = c.oc.Length;
            float r = Math.Abs(lu - ll) + 0.01f + (float)rng.NextDouble() * (lu + ll - Math.Abs(lu - ll) - 0.02f);
            c.child = c.pa + MathTestUtil.RandomUnit(rng) * r;
            c.mid = c.pa + RandomVec(rng, 0.6f);
            c.pole = MathTestUtil.RandomUnit(rng);
            c.ta = (float)((rng.NextDouble() * 2 - 1) * Math.PI);
            c.tb = (float)((rng.NextDouble() * 2 - 1) * Math.PI);
            return c;
        }

        static void Solve(in Case c, in LimbSettings s, out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child) =>
            LimbIK.Solve(c.pa, c.gpp, c.ob, c.oc, c.mid, c.child, c.pole, c.ta, c.tb, s, out qa, out qb, out mid, out child);

        [Test]
        public void ReachableTargetsKeepBothBoneLengthsAndAreReached()
        {
            var rng = new Random(100);
            var s = new LimbSettings(1f, 0f, 180f, 1f);
            for (int i = 0; i < 2000; i++)
            {
                Case c = RandomReachableCase(rng);
                Solve(c, s, out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
                // Independent forward kinematics of the two bones.
                Quat ga = c.gpp * qa;
                Vec3 fkMid = c.pa + ga * c.ob;
                Vec3 fkChild = fkMid + (ga * qb) * c.oc;
                Assert.That(Vec3.Distance(fkMid, c.pa), Is.EqualTo(c.ob.Length).Within(1e-5f));
                Assert.That(Vec3.Distance(fkChild, fkMid), Is.EqualTo(c.oc.Length).Within(1e-5f));
                Assert.That(Vec3.Distance(fkChild, c.child), Is.LessThan(1e-5f), "child reaches a reachable target");
                Assert.That(Vec3.Distance(fkMid, mid), Is.LessThan(1e-5f));
                Assert.That(Vec3.Distance(fkChild, child), Is.LessThan(1e-5f));
            }
        }

        [Test]
        public void MidJointIsTheOrbitPointClosestToThePrediction()
        {
            var rng = new Random(101);
            var s = new LimbSettings(1f, 0f, 180f, 1f);
            for (int i = 0; i < 40; i++)
            {
                Case c = RandomReachableCase(rng);
                Solve(c, s, out _, out _, out Vec3 mid, out _);
                // Brute force over the orbit: every mid position with |mid-pa| = lu and |child-mid| = ll.
                double lu = c.ob.Length, ll = c.oc.Length;
                Vec3 d = c.child - c.pa;
                double r = d.Length;
                Vec3 u = d / (float)r;
                double cosPhi = (lu * lu + r * r - ll * ll) / (2 * lu * r);
                double sinPhi = Math.Sqrt(Math.Max(0, 1 - cosPhi * cosPhi));
                Vec3 e1 = Rotation.AnyPerpendicular(u), e2 = Vec3.Cross(u, e1);
                double best = double.MaxValue; Vec3 bestMid = Vec3.Zero;
                const int samples = 10000;
                for (int k = 0; k < samples; k++)
                {
                    double psi = 2 * Math.PI * k / samples;
                    Vec3 p = c.pa + u * (float)(lu * cosPhi) + (e1 * (float)Math.Cos(psi) + e2 * (float)Math.Sin(psi)) * (float)(lu * sinPhi);
                    double dist = Vec3.Distance(p, c.mid);
                    if (dist < best) { best = dist; bestMid = p; }
                }
                // Grid spacing 2 pi lu sinPhi / 10000 < 0.4 mm; the solver must be at least as close as the grid.
                Assert.That(Vec3.Distance(mid, c.mid), Is.LessThanOrEqualTo(best + 1e-5));
                Assert.That(Vec3.Distance(mid, bestMid), Is.LessThan(5e-4f));
            }
        }

        [Test]
        public void RightAngleClosedForm()
        {
            // Upper and lower 1 m along +X in a neutral parent; target at (1, 0, 1): the elbow bends 90 degrees and,
            // with the prediction above the axis at +X, the mid joint is exactly at (1, 0, 0).
            var s = new LimbSettings(1f, 0f, 180f, 1f);
            LimbIK.Solve(Vec3.Zero, Quat.Identity, Vec3.UnitX, Vec3.UnitX, new Vec3(2f, 0f, -0.5f), new Vec3(1f, 0f, 1f),
                Vec3.UnitY, 0f, 0f, s, out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
            Assert.That(Vec3.Distance(mid, Vec3.UnitX), Is.LessThan(1e-5f));
            Assert.That(Vec3.Distance(child, new Vec3(1, 0, 1)), Is.LessThan(1e-5f));
            Assert.That(MathTestUtil.QuatDistance(qa, Quat.Identity), Is.LessThan(1e-6f));
            // The lower bone turns from +X to +Z: -90 degrees about +Y (Unity: +90 about Y turns +Z to +X).
            Assert.That(MathTestUtil.QuatDistance(qb, Quat.AxisAngle(Vec3.UnitY, -MathF.PI / 2)), Is.LessThan(1e-6f));
        }

        [Test]
        public void TwistRotatesAboutTheRestBoneWithoutMovingIt()
        {
            var s = LimbSettings.Default;
            var pa = new Vec3(0.2f, 1.4f, 0f);
            LimbIK.Solve(pa, Quat.Identity, new Vec3(-0.3f, 0, 0), new Vec3(-0.25f, 0, 0), pa + new Vec3(-0.2f, -0.2f, 0),
                pa + new Vec3(-0.3f, -0.2f, 0.2f), -Vec3.UnitZ, 0f, 0f, s, out Quat qa0, out Quat qb0, out Vec3 m0, out Vec3 c0);
            LimbIK.Solve(pa, Quat.Identity, new Vec3(-0.3f, 0, 0), new Vec3(-0.25f, 0, 0), pa + new Vec3(-0.2f, -0.2f, 0),
                pa + new Vec3(-0.3f, -0.2f, 0.2f), -Vec3.UnitZ, 0.7f, -0.4f, s, out Quat qa1, out Quat qb1, out Vec3 m1, out Vec3 c1);
            Assert.That(Vec3.Distance(m0, m1), Is.LessThan(1e-5f));
            Assert.That(Vec3.Distance(c0, c1), Is.LessThan(1e-5f));
            Assert.That(SwingTwist.TwistAngle(qa1, -Vec3.UnitX), Is.EqualTo(0.7f).Within(1e-5f));
            Assert.That(SwingTwist.TwistAngle(qb1, -Vec3.UnitX), Is.EqualTo(-0.4f).Within(1e-5f));
            Assert.That(MathTestUtil.QuatDistance(qa0, qa1), Is.GreaterThan(0.1f));
        }

        [Test]
        public void TargetBeyondReachStretchesAlongTheTargetDirection()
        {
            var s = LimbSettings.Default;
            Vec3 target = new Vec3(3f, 4f, 0f); // 5 m away, limb 0.5 m
            LimbIK.Solve(Vec3.Zero, Quat.Identity, new Vec3(0.25f, 0, 0), new Vec3(0.25f, 0, 0), new Vec3(0.1f, 0.2f, 0.1f),
                target, Vec3.UnitZ, 0f, 0f, s, out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
            Assert.That(qa.IsFinite && qb.IsFinite && mid.IsFinite && child.IsFinite, Is.True);
            Assert.That(child.Length, Is.EqualTo(0.5f * LimbSettings.DefaultMaxReach).Within(1e-5f));
            Assert.That(Vec3.Distance(child / child.Length, target / target.Length), Is.LessThan(1e-5f));
            Assert.That(mid.Length, Is.EqualTo(0.25f).Within(1e-5f));
            Assert.That(Vec3.Distance(child, mid), Is.EqualTo(0.25f).Within(1e-5f));
        }

        [Test]
        public void DegenerateInputsGiveFiniteResultsWithBonesIntact()
        {
            var s = LimbSettings.Default;
            Vec3 ob = new Vec3(0, -0.4f, 0), oc = new Vec3(0, -0.42f, 0);
            Quat g = Quat.YawRotation(0.3f);
            Vec3 pa = new Vec3(0.1f, 0.9f, 0.2f);
            var targets = new (Vec3 mid, Vec3 child, Vec3 pole)[]
            {
                (pa + new Vec3(0, -0.4f, 0), pa, Vec3.UnitZ),                          // child at the parent
                (pa + new Vec3(0, -0.3f, 0), pa + new Vec3(0, -0.6f, 0), Vec3.UnitZ),  // mid on the axis -> pole
                (pa + new Vec3(0, -0.3f, 0), pa + new Vec3(0, -0.6f, 0), Vec3.UnitY * -1f), // pole on the axis too
                (pa + new Vec3(0, -0.3f, 0), pa + new Vec3(0, -0.6f, 0), Vec3.Zero),
                (pa, pa, Vec3.Zero),                                                  // everything at the parent
                (pa + new Vec3(0, 0.4f, 0), pa + new Vec3(0, 0.8f, 0), Vec3.UnitZ),   // bones antiparallel to rest
                (new Vec3(float.NaN, 0, 0), new Vec3(0, float.PositiveInfinity, 0), new Vec3(float.NaN, 1, 1)),
                (pa + new Vec3(1e-7f, 0, 0), pa + new Vec3(0, 1e-7f, 0), Vec3.UnitZ),
            };
            foreach (var t in targets)
            {
                LimbIK.Solve(pa, g, ob, oc, t.mid, t.child, t.pole, 0.3f, float.NaN, s,
                    out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
                string msg = $"mid {t.mid} child {t.child} pole {t.pole}";
                Assert.That(qa.IsFinite && qb.IsFinite && mid.IsFinite && child.IsFinite, Is.True, msg);
                Assert.That(Vec3.Distance(mid, pa), Is.EqualTo(0.4f).Within(1e-5f), msg);
                Assert.That(Vec3.Distance(child, mid), Is.EqualTo(0.42f).Within(1e-5f), msg);
                Assert.That(Math.Abs(qa.LengthSquared - 1f), Is.LessThan(1e-5f), msg);
            }
        }

        [Test]
        public void InvalidBonesOrParentGiveTheDocumentedFallback()
        {
            var s = LimbSettings.Default;
            LimbIK.Solve(Vec3.UnitY, Quat.Identity, new Vec3(float.NaN, 0, 0), Vec3.UnitX, Vec3.UnitX, Vec3.UnitZ, Vec3.UnitZ,
                0f, 0f, s, out Quat qa, out Quat qb, out Vec3 mid, out Vec3 child);
            Assert.That(qa, Is.EqualTo(Quat.Identity));
            Assert.That(qb, Is.EqualTo(Quat.Identity));
            Assert.That(mid, Is.EqualTo(Vec3.UnitY));
            Assert.That(child, Is.EqualTo(Vec3.UnitY));
            LimbIK.Solve(Vec3.UnitY, Quat.Identity, Vec3.UnitX, Vec3.Zero, Vec3.UnitX, Vec3.UnitZ, Vec3.UnitZ,
                0f, 0f, s, out qa, out _, out mid, out _);
            Assert.That(qa, Is.EqualTo(Quat.Identity));
            LimbIK.Solve(new Vec3(float.NaN, 0, 0), new Quat(float.NaN, 0, 0, 1), Vec3.UnitX, Vec3.UnitX, Vec3.UnitX,
                new Vec3(1, 1, 0), Vec3.UnitZ, 0f, 0f, s, out qa, out qb, out mid, out child);
            Assert.That(qa.IsFinite && qb.IsFinite && mid.IsFinite && child.IsFinite, Is.True);
            Assert.That(mid.Length, Is.EqualTo(1f).Within(1e-5f), "parent taken at the origin");
        }

        [Test]
        public void MidOnTheAxisBendsTowardsThePole()
        {
            var s = LimbSettings.Default;
            Vec3 pole = new Vec3(0, 0, 1);
            LimbIK.RefinePositions(Vec3.Zero, 0.4f, 0.4f, new Vec3(0, -0.2f, 0), new Vec3(0, -0.6f, 0), -Vec3.UnitY, pole, s,
                out Vec3 mid, out _);
            Assert.That(mid.z, Is.GreaterThan(0.1f));
            Assert.That(Math.Abs(mid.x), Is.LessThan(1e-6f));
        }

        [Test]
        public void BendLimitsBoundTheReach()
        {
            float lu = 0.3f, ll = 0.3f;
            var s = new LimbSettings(1f, 30f, 90f, 1f);
            LimbIK.ReachLimits(lu, ll, s, out float min, out float max);
            Assert.That(min, Is.EqualTo(MathF.Sqrt(0.18f)).Within(1e-6f));                   // chord at 90 degrees
            Assert.That(max, Is.EqualTo(MathF.Sqrt(0.18f + 0.18f * MathF.Cos(MathF.PI / 6))).Within(1e-6f));
            LimbIK.RefinePositions(Vec3.Zero, lu, ll, new Vec3(0.1f, 0, 0.1f), new Vec3(0.05f, 0, 0), Vec3.UnitX, Vec3.UnitZ, s,
                out Vec3 mid, out Vec3 child);
            Assert.That(child.Length, Is.EqualTo(min).Within(1e-6f));
            // Bend = angle between the bone directions.
            Vec3 b1 = mid / mid.Length, b2 = (child - mid) / (child - mid).Length;
            Assert.That(MathF.Acos(Vec3.Dot(b1, b2)) * 180f / MathF.PI, Is.EqualTo(90f).Within(0.01f));
            // Contradictory settings: the upper end wins and the result stays finite.
            LimbIK.ReachLimits(lu, ll, new LimbSettings(1f, 170f, 10f, float.NaN), out min, out max);
            Assert.That(float.IsFinite(min) && float.IsFinite(max), Is.True);
        }

        [Test]
        public void ZeroInitialisedSettingsMeanTheDefaults()
        {
            LimbSettings z = default(LimbSettings).Sanitized();
            Assert.That(z.maxReach, Is.EqualTo(LimbSettings.DefaultMaxReach));
            Assert.That(z.maxBendDegrees, Is.EqualTo(LimbSettings.DefaultMaxBendDegrees));
            Assert.That(z.targetWeight, Is.EqualTo(LimbSettings.DefaultTargetWeight));
            // Only the all-zero value is special: an explicit zero weight with other fields set stays zero.
            Assert.That(new LimbSettings(0f, 0f, 175f, 0.9999f).Sanitized().targetWeight, Is.EqualTo(0f));
        }

        [Test]
        public void SoftReachMatchesItsClosedFormAndNeverPassesTheCap()
        {
            const float max = 0.8f, w = 0.008f;
            float start = max - w, previous = 0f;
            for (int i = 0; i <= 4000; i++)
            {
                float d = i * 0.0005f;
                float r = LimbIK.SoftReach(d, max, w);
                double want = d <= start ? d : start + w * (1.0 - Math.Exp((start - (double)d) / w));
                Assert.That(r, Is.EqualTo((float)want).Within(2e-7f), $"distance {d}");
                Assert.That(r, Is.LessThanOrEqualTo(max));
                Assert.That(r, Is.GreaterThanOrEqualTo(previous));
                previous = r;
            }
            Assert.That(max - LimbIK.SoftReach(max, max, w), Is.EqualTo(w / MathF.E).Within(1e-6f)); // w/e short at the cap
            Assert.That(LimbIK.SoftReach(0.9f, max, 0f), Is.EqualTo(0.9f));
            Assert.That(LimbIK.SoftReach(0.9f, max, float.NaN), Is.EqualTo(0.9f));
        }

        [Test]
        public void SoftLegsStopShortOfANearlyStraightTargetByTheSoftReach()
        {
            float lu = 0.42f, ll = 0.41f, length = lu + ll;
            LimbSettings soft = LimbSettings.LegDefault, hard = soft;
            hard.softness = 0f;
            float knee = 0f, kneeHard = 0f, gain = 0f, gainHard = 0f;
            for (int i = 0; i <= 200; i++)
            {
                float d = length * (0.990f + 0.0099f * i / 200f);
                var child = new Vec3(0f, -d, 0f);
                var mid = new Vec3(0f, -0.5f * d, 0.1f);
                LimbIK.RefinePositions(Vec3.Zero, lu, ll, mid, child, -Vec3.UnitY, Vec3.UnitZ, soft, out Vec3 m, out Vec3 c);
                LimbIK.RefinePositions(Vec3.Zero, lu, ll, mid, child, -Vec3.UnitY, Vec3.UnitZ, hard, out Vec3 mh, out _);
                float want = LimbIK.SoftReach(d, length * LimbSettings.DefaultMaxReach, LimbSettings.DefaultLegSoftness * length);
                Assert.That(c.Length, Is.EqualTo(want).Within(2e-6f));
                Assert.That(m.Length, Is.EqualTo(lu).Within(2e-6f));
                Assert.That((c - m).Length, Is.EqualTo(ll).Within(2e-6f));
                if (i > 0)
                {
                    float step = length * 0.0099f / 200f;
                    gain = MathF.Max(gain, MathF.Abs(m.z - knee) / step);
                    gainHard = MathF.Max(gainHard, MathF.Abs(mh.z - kneeHard) / step);
                }
                knee = m.z;
                kneeHard = mh.z;
            }
            // How far the knee swings per metre of ankle motion near full extension: the reason for the soft reach.
            Assert.That(gainHard, Is.GreaterThan(4f * gain), $"hard {gainHard}, soft {gain}");
        }

        [Test]
        public void EachLimbKeepsItsOwnDefaults()
        {
            Assert.That(IkSettings.Default.Get(Limb.LeftLeg).softness, Is.EqualTo(LimbSettings.DefaultLegSoftness));
            Assert.That(IkSettings.Default.Get(Limb.LeftArm).softness, Is.EqualTo(0f));
            // Unset limbs inside settings that are otherwise set take their limb's defaults, not the arms'.
            var partial = new IkSettings { leftArm = new LimbSettings(0.5f, 0f, 175f, 0.9999f), footPlantWeight = 0.3f };
            Assert.That(partial.Get(Limb.RightLeg).softness, Is.EqualTo(LimbSettings.DefaultLegSoftness));
            Assert.That(partial.Get(Limb.RightArm).softness, Is.EqualTo(0f));
            Assert.That(default(IkSettings).Get(Limb.LeftLeg).softness, Is.EqualTo(LimbSettings.DefaultLegSoftness));
            // A non-finite softness takes the given defaults' value; out-of-range values are clamped.
            var bad = new LimbSettings(1f, 0f, 175f, 0.9999f, float.NaN);
            Assert.That(bad.Sanitized(LimbSettings.LegDefault).softness, Is.EqualTo(LimbSettings.DefaultLegSoftness));
            Assert.That(bad.Sanitized().softness, Is.EqualTo(0f));
            Assert.That(new LimbSettings(1f, 0f, 175f, 0.9999f, 3f).Sanitized().softness, Is.EqualTo(LimbSettings.MaxSoftness));
            Assert.That(new LimbSettings(1f, 0f, 175f, 0.9999f, -1f).Sanitized().softness, Is.EqualTo(0f));
        }

        [Test]
        public void SolveAllocatesNoManagedMemory()
        {
            var rng = new Random(102);
            Case c = RandomReachableCase(rng);
            var s = LimbSettings.Default;
            float acc = 0f;
            AllocationMeter.AssertNoAllocation(10000, i =>
            {
                Case ci = c;
                ci.child.x += i * 1e-7f;
                Solve(ci, s, out Quat qa, out _, out _, out _);
                acc += qa.w;
            }, "LimbIK.Solve");
            Assert.That(float.IsFinite(acc), Is.True);
        }
    }
}
