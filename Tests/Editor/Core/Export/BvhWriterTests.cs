using System;
using System.Collections.Generic;
using System.Globalization;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class BvhWriterTests
    {
        /// <summary>Just enough BVH reading to check the writer: hierarchy, offsets, channels, motion rows.</summary>
        sealed class ParsedBvh
        {
            public readonly List<string> names = new List<string>();
            public readonly List<int> parents = new List<int>();
            public readonly List<double[]> offsets = new List<double[]>();
            public readonly List<string[]> channels = new List<string[]>();
            public readonly List<double[]> endSites = new List<double[]>();
            public int frames;
            public double frameTime;
            public readonly List<double[]> rows = new List<double[]>();

            public static ParsedBvh Parse(string text)
            {
                var p = new ParsedBvh();
                string[] tok = text.Split(new[] { ' ', '\t', '\n', '\r' }, StringSplitOptions.RemoveEmptyEntries);
                int i = 0;
                Assert.AreEqual("HIERARCHY", tok[i++]);
                var stack = new Stack<int>();
                int current = -1;
                bool inEnd = false;
                while (tok[i] != "MOTION")
                {
                    string t = tok[i++];
                    if (t == "ROOT" || t == "JOINT")
                    {
                        p.names.Add(tok[i++]);
                        p.parents.Add(stack.Count > 0 ? stack.Peek() : -1);
                        p.offsets.Add(null);
                        p.channels.Add(new string[0]);
                        p.endSites.Add(null);
                        current = p.names.Count - 1;
                    }
                    else if (t == "End") { Assert.AreEqual("Site", tok[i++]); inEnd = true; }
                    else if (t == "{") { if (!inEnd) stack.Push(current); }
                    else if (t == "}")
                    {
                        if (inEnd) inEnd = false;
                        else { stack.Pop(); current = stack.Count > 0 ? stack.Peek() : -1; }
                    }
                    else if (t == "OFFSET")
                    {
                        var o = new[] { D(tok[i++]), D(tok[i++]), D(tok[i++]) };
                        if (inEnd) p.endSites[current] = o; else p.offsets[current] = o;
                    }
                    else if (t == "CHANNELS")
                    {
                        int n = int.Parse(tok[i++], CultureInfo.InvariantCulture);
                        var ch = new string[n];
                        for (int k = 0; k < n; k++) ch[k] = tok[i++];
                        p.channels[current] = ch;
                    }
                    else Assert.Fail("unexpected token " + t);
                }
                i++;
                Assert.AreEqual("Frames:", tok[i++]);
                p.frames = int.Parse(tok[i++], CultureInfo.InvariantCulture);
                Assert.AreEqual("Frame", tok[i++]);
                Assert.AreEqual("Time:", tok[i++]);
                p.frameTime = D(tok[i++]);
                int perRow = 0;
                foreach (string[] c in p.channels) perRow += c.Length;
                for (int f = 0; f < p.frames; f++)
                {
                    var row = new double[perRow];
                    for (int k = 0; k < perRow; k++) row[k] = D(tok[i++]);
                    p.rows.Add(row);
                }
                Assert.AreEqual(tok.Length, i, "nothing after the motion rows");
                return p;
            }

            static double D(string s) => double.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture);

            /// <summary>Right-handed rotation about a basis axis, row-major 3x3.</summary>
            static double[,] Axis(char axis, double deg)
            {
                double a = deg * Math.PI / 180, c = Math.Cos(a), s = Math.Sin(a);
                switch (axis)
                {
                    case 'X': return new[,] { { 1, 0, 0 }, { 0, c, -s }, { 0, s, c } };
                    case 'Y': return new[,] { { c, 0, s }, { 0, 1, 0 }, { -s, 0, c } };
                    default: return new[,] { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } };
                }
            }

            static double[,] Mul(double[,] a, double[,] b)
            {
                var m = new double[3, 3];
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++)
                        m[r, c] = a[r, 0] * b[0, c] + a[r, 1] * b[1, c] + a[r, 2] * b[2, c];
                return m;
            }

            static double[] Apply(double[,] m, double[] v) => new[]
            {
                m[0, 0] * v[0] + m[0, 1] * v[1] + m[0, 2] * v[2],
                m[1, 0] * v[0] + m[1, 1] * v[1] + m[1, 2] * v[2],
                m[2, 0] * v[0] + m[2, 1] * v[1] + m[2, 2] * v[2],
            };

            /// <summary>World positions (BVH units) and rotations of every joint at a frame, channels in listed order.</summary>
            public void Fk(int frame, out double[][] pos, out double[][,] rot)
            {
                pos = new double[names.Count][];
                rot = new double[names.Count][,];
                double[] row = rows[frame];
                int at = 0;
                for (int j = 0; j < names.Count; j++)
                {
                    var local = new double[,] { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
                    var t = (double[])offsets[j].Clone();
                    foreach (string ch in channels[j])
                    {
                        double v = row[at++];
                        int axis = ch[0] - 'X';
                        if (ch.EndsWith("position")) t[axis] = v;
                        else local = Mul(local, Axis(ch[0], v));
                    }
                    int p = parents[j];
                    if (p < 0) { pos[j] = t; rot[j] = local; }
                    else
                    {
                        double[] o = Apply(rot[p], t);
                        pos[j] = new[] { pos[p][0] + o[0], pos[p][1] + o[1], pos[p][2] + o[2] };
                        rot[j] = Mul(rot[p], local);
                    }
                }
            }
        }

        static Quat RandomRotation(ref Pcg32 rng)
        {
            var q = new Quat((float)rng.NextGaussian(), (float)rng.NextGaussian(), (float)rng.NextGaussian(), (float)rng.NextGaussian());
            return Quat.NormalizeSafe(q);
        }

        static void RandomMotion(int frames, out BodyShape shape, out Vec3[] roots, out Quat[] local)
        {
            var rng = new Pcg32(42);
            shape = BodyShape.Default;
            roots = new Vec3[frames];
            local = new Quat[frames * Skeleton.JointCount];
            for (int f = 0; f < frames; f++)
            {
                roots[f] = new Vec3((float)rng.NextGaussian(), 0.9f + 0.1f * (float)rng.NextGaussian(), (float)rng.NextGaussian());
                for (int j = 0; j < Skeleton.JointCount; j++) local[f * Skeleton.JointCount + j] = RandomRotation(ref rng);
            }
            // Gimbal-lock rotations (X angle of ±90° in BVH space) on the first frame.
            local[3] = Quat.AxisAngle(Vec3.UnitX, MathF.PI / 2);
            local[4] = Quat.AxisAngle(Vec3.UnitX, -MathF.PI / 2) * Quat.AxisAngle(Vec3.UnitY, 0.7f);
            local[6] = Quat.AxisAngle(Vec3.UnitZ, 0.4f) * Quat.AxisAngle(Vec3.UnitX, MathF.PI / 2);
        }

        [Test]
        public void ParsedBackTheFkReproducesTheJointPositions()
        {
            const int frames = 12;
            RandomMotion(frames, out BodyShape shape, out Vec3[] roots, out Quat[] local);
            ParsedBvh bvh = ParsedBvh.Parse(BvhWriter.ToText(shape, roots, local));
            Assert.AreEqual(Skeleton.JointCount, bvh.names.Count);
            Assert.AreEqual(frames, bvh.frames);
            Assert.AreEqual(1.0 / 60, bvh.frameTime, 1e-9);
            var index = new int[Skeleton.JointCount];
            for (int k = 0; k < bvh.names.Count; k++) index[Skeleton.IndexOf(bvh.names[k])] = k;

            Span<Vec3> gp = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> gr = stackalloc Quat[Skeleton.JointCount];
            double worst = 0, worstRot = 0;
            for (int f = 0; f < frames; f++)
            {
                ForwardKinematics.Compute(shape, roots[f], Quat.Identity, new ReadOnlySpan<Quat>(local, f * 22, 22), gp, gr);
                bvh.Fk(f, out double[][] pos, out double[][,] rot);
                for (int j = 0; j < Skeleton.JointCount; j++)
                {
                    int k = index[j];
                    Assert.AreEqual(Skeleton.Parent(j) < 0 ? -1 : index[Skeleton.Parent(j)], bvh.parents[k]);
                    // Back to Unity: mirror X, centimetres to metres.
                    var unity = new Vec3((float)(-pos[k][0] / 100), (float)(pos[k][1] / 100), (float)(pos[k][2] / 100));
                    worst = Math.Max(worst, Vec3.Distance(unity, gp[j]));
                    // The mirrored world rotation, applied to a test vector, matches the Unity rotation.
                    var v = new Vec3(0.3f, -0.5f, 0.8f);
                    Vec3 expected = gr[j] * v;
                    double[,] m = rot[k];
                    var mv = new Vec3(
                        (float)-(m[0, 0] * -v.x + m[0, 1] * v.y + m[0, 2] * v.z),
                        (float)(m[1, 0] * -v.x + m[1, 1] * v.y + m[1, 2] * v.z),
                        (float)(m[2, 0] * -v.x + m[2, 1] * v.y + m[2, 2] * v.z));
                    worstRot = Math.Max(worstRot, Vec3.Distance(mv, expected));
                }
            }
            TestContext.WriteLine($"worst joint position error {worst:E2} m, rotation error {worstRot:E2}");
            Assert.Less(worst, 2e-5);
            Assert.Less(worstRot, 1e-5);
        }

        [Test]
        public void RestPoseOffsetsAreMirroredCentimetres()
        {
            BodyShape shape = BodyShape.Default;
            ParsedBvh bvh = ParsedBvh.Parse(BvhWriter.ToText(shape, new[] { new Vec3(0.1f, 0.9f, 0.2f) }, Identity22()));
            int lShoulder = bvh.names.IndexOf("L_shoulder");
            Vec3 o = shape[(int)Joint.LeftShoulder];
            Assert.AreEqual(-o.x * 100, bvh.offsets[lShoulder][0], 1e-4);
            Assert.AreEqual(o.y * 100, bvh.offsets[lShoulder][1], 1e-4);
            Assert.AreEqual(o.z * 100, bvh.offsets[lShoulder][2], 1e-4);
            CollectionAssert.AreEqual(new[] { "Xposition", "Yposition", "Zposition", "Zrotation", "Xrotation", "Yrotation" }, bvh.channels[0]);
            CollectionAssert.AreEqual(new[] { "Zrotation", "Xrotation", "Yrotation" }, bvh.channels[lShoulder]);
            Assert.AreEqual(-10.0, bvh.rows[0][0], 1e-4);
            for (int k = 3; k < bvh.rows[0].Length; k++) Assert.AreEqual(0.0, bvh.rows[0][k], 1e-9, "identity -> zero angles");
            // Leaves carry an End Site half their bone further on; inner joints none.
            int wrist = bvh.names.IndexOf("L_wrist");
            Assert.IsNotNull(bvh.endSites[wrist]);
            Assert.AreEqual(-shape[(int)Joint.LeftWrist].x * 50, bvh.endSites[wrist][0], 1e-4);
            Assert.IsNull(bvh.endSites[lShoulder]);
        }

        static Quat[] Identity22()
        {
            var q = new Quat[22];
            for (int j = 0; j < 22; j++) q[j] = Quat.Identity;
            return q;
        }

        [Test]
        public void EulerAnglesMatchClosedForms()
        {
            // A Unity rotation about +Y by a is, mirrored, a rotation about +Y by -a in BVH space.
            BvhWriter.ToBvhEulerZXY(Quat.AxisAngle(Vec3.UnitY, 0.5f), out double z, out double x, out double y);
            Assert.AreEqual(0, z, 1e-5); Assert.AreEqual(0, x, 1e-5); Assert.AreEqual(-0.5 * 180 / Math.PI, y, 1e-4);
            // About +X: the mirror keeps X, so the angle keeps its sign.
            BvhWriter.ToBvhEulerZXY(Quat.AxisAngle(Vec3.UnitX, 0.3f), out z, out x, out y);
            Assert.AreEqual(0.3 * 180 / Math.PI, x, 1e-4); Assert.AreEqual(0, z, 1e-5); Assert.AreEqual(0, y, 1e-5);
            BvhWriter.ToBvhEulerZXY(Quat.AxisAngle(Vec3.UnitZ, 1.2f), out z, out x, out y);
            Assert.AreEqual(-1.2 * 180 / Math.PI, z, 1e-4);
        }

        [Test]
        public void NonFiniteInputStaysLoadable()
        {
            Quat[] local = Identity22();
            local[5] = new Quat(float.NaN, 0, 0, 1);
            string text = BvhWriter.ToText(BodyShape.Default, new[] { new Vec3(float.PositiveInfinity, 0, 0) }, local);
            StringAssert.DoesNotContain("NaN", text);
            StringAssert.DoesNotContain("Infinity", text);
            ParsedBvh bvh = ParsedBvh.Parse(text);
            Assert.AreEqual(0.0, bvh.rows[0][0]);
        }

        [Test]
        public void SessionGroundTruthExportsOnTheSessionBody()
        {
            Session s = SessionTestData.GoldenSession(3, 4);
            for (int i = 0; i < s.localRotations.Length; i++) s.localRotations[i] = Quat.Identity;
            var sw = new System.IO.StringWriter();
            BvhWriter.WriteGroundTruth(sw, s);
            ParsedBvh bvh = ParsedBvh.Parse(sw.ToString());
            Assert.AreEqual(4, bvh.frames);
            int knee = bvh.names.IndexOf("L_knee");
            Assert.AreEqual(-s.metadata.restOffsets[(int)Joint.LeftKnee].x * 100, bvh.offsets[knee][0], 1e-4);
            Assert.AreEqual(s.metadata.restOffsets[(int)Joint.LeftKnee].y * 100, bvh.offsets[knee][1], 1e-4);
        }
    }
}
