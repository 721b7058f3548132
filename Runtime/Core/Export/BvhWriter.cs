using System;
using System.Globalization;
using System.IO;
using System.Text;

namespace EgoMDM.Core
{
    /// <summary>
    /// Writes body motion as BVH for DCC tools: right-handed Y-up centimetres (Unity's X mirrored back, as
    /// body-model.md's import does in reverse), "Zrotation Xrotation Yrotation" channels meaning
    /// <c>R = Rz * Rx * Ry</c> on column vectors, the hierarchy of the 22 joints with the body's rest offsets.
    /// Every leaf gets an End Site half its own bone further along that bone, so tools draw the hands, head and toes.
    /// </summary>
    public static class BvhWriter
    {
        public const float DefaultFps = 60f;
        const double MetresToCentimetres = 100.0;
        const double RadToDeg = 180.0 / Math.PI;
        // Below this |cos| of the X angle the Z and Y angles are no longer separable (gimbal lock).
        const double GimbalCos = 1e-9;

        /// <summary>
        /// Writes frames given as root positions (one per frame) and local rotations (22 per frame, entry 0 the
        /// pelvis's world rotation), all in Unity space. A non-finite rotation is written as identity and a
        /// non-finite root position as the previous frame's (the origin on the first): the file stays loadable.
        /// </summary>
        public static void Write(TextWriter w, in BodyShape shape, ReadOnlySpan<Vec3> rootPositions,
            ReadOnlySpan<Quat> localRotations, float fps = DefaultFps)
        {
            int J = Skeleton.JointCount;
            int frames = Math.Min(rootPositions.Length, localRotations.Length / J);
            Span<int> order = stackalloc int[J];
            WriteHierarchy(w, shape, order);
            WriteMotionHeader(w, frames, fps);
            var line = new StringBuilder(64 * J);
            Vec3 lastRoot = Vec3.Zero;
            for (int f = 0; f < frames; f++)
            {
                Vec3 root = rootPositions[f].IsFinite ? rootPositions[f] : lastRoot;
                lastRoot = root;
                WriteFrame(line, root, localRotations.Slice(f * J, J), order);
                w.Write(line.ToString());
                w.Write('\n');
            }
        }

        /// <summary>Writes decoded poses (their root positions and local rotations).</summary>
        public static void Write(TextWriter w, in BodyShape shape, ReadOnlySpan<BodyPose> poses, float fps = DefaultFps)
        {
            int J = Skeleton.JointCount;
            Span<int> order = stackalloc int[J];
            Span<Quat> local = stackalloc Quat[J];
            WriteHierarchy(w, shape, order);
            WriteMotionHeader(w, poses.Length, fps);
            var line = new StringBuilder(64 * J);
            Vec3 lastRoot = Vec3.Zero;
            for (int f = 0; f < poses.Length; f++)
            {
                Vec3 root = poses[f].rootPosition.IsFinite ? poses[f].rootPosition : lastRoot;
                lastRoot = root;
                poses[f].CopyLocalRotations(local);
                WriteFrame(line, root, local, order);
                w.Write(line.ToString());
                w.Write('\n');
            }
        }

        public static string ToText(in BodyShape shape, ReadOnlySpan<Vec3> rootPositions, ReadOnlySpan<Quat> localRotations,
            float fps = DefaultFps)
        {
            var sw = new StringWriter(CultureInfo.InvariantCulture) { NewLine = "\n" };
            Write(sw, shape, rootPositions, localRotations, fps);
            return sw.ToString();
        }

        /// <summary>
        /// Writes the file whole or not at all (<see cref="AtomicFile"/>): a process killed while writing leaves the
        /// previous file as it was, never a fragment.
        /// </summary>
        public static void WriteFile(string path, in BodyShape shape, ReadOnlySpan<Vec3> rootPositions,
            ReadOnlySpan<Quat> localRotations, float fps = DefaultFps)
        {
            using (AtomicFile file = AtomicFile.Create(path))
            {
                using (var sw = OpenText(file))
                    Write(sw, shape, rootPositions, localRotations, fps);
                file.Commit();
            }
        }

        /// <summary>The ground truth of a recorded session (<see cref="WriteGroundTruth(TextWriter, Session)"/>), whole or not at all.</summary>
        public static void WriteGroundTruthFile(string path, Session session)
        {
            using (AtomicFile file = AtomicFile.Create(path))
            {
                using (var sw = OpenText(file))
                    WriteGroundTruth(sw, session);
                file.Commit();
            }
        }

        static StreamWriter OpenText(AtomicFile file) =>
            new StreamWriter(file.Stream, new UTF8Encoding(false), 1 << 16, leaveOpen: true) { NewLine = "\n" };

        /// <summary>
        /// The ground truth of a recorded session, on the session's body (the default body when it has none).
        /// </summary>
        public static void WriteGroundTruth(TextWriter w, Session session)
        {
            BodyShape shape = session.metadata.restOffsets != null && session.metadata.restOffsets.Length == Skeleton.JointCount
                ? BodyShape.FromOffsets(session.metadata.restOffsets)
                : BodyShape.Default;
            float fps = session.metadata.bodyFrameRate > 0f ? session.metadata.bodyFrameRate : DefaultFps;
            Write(w, shape, session.rootPositions, session.localRotations, fps);
        }

        /// <summary>Unity (left-handed) to BVH (right-handed) point or offset, metres to centimetres.</summary>
        public static void ToBvhPosition(Vec3 p, out double x, out double y, out double z)
        {
            x = -p.x * MetresToCentimetres;
            y = p.y * MetresToCentimetres;
            z = p.z * MetresToCentimetres;
        }

        /// <summary>
        /// Angles (degrees) with <c>M = Rz(z) Rx(x) Ry(y)</c> for the BVH-space (X-mirrored) rotation of a Unity
        /// quaternion. In gimbal lock (x = ±90°) y is set to 0 and z carries the whole remaining turn.
        /// </summary>
        public static void ToBvhEulerZXY(Quat unityRotation, out double zDeg, out double xDeg, out double yDeg)
        {
            // Normalised in double: a float quaternion's |q| = 1 +- 1e-7 would otherwise skew the matrix enough to
            // misplace a near-locked rotation by 1e-4 rad.
            double qx = unityRotation.x, qy = unityRotation.y, qz = unityRotation.z, qw = unityRotation.w;
            double n = Math.Sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
            if (!(n > 1e-12) || double.IsInfinity(n)) { qx = 0; qy = 0; qz = 0; qw = 1; n = 1; }
            // Mirroring X conjugates the rotation by diag(-1, 1, 1): (x, y, z, w) -> (x, -y, -z, w).
            qx /= n; qy = -qy / n; qz = -qz / n; qw /= n;
            double m00 = 1 - 2 * (qy * qy + qz * qz), m01 = 2 * (qx * qy - qz * qw);
            double m10 = 2 * (qx * qy + qz * qw), m11 = 1 - 2 * (qx * qx + qz * qz);
            double m20 = 2 * (qx * qz - qy * qw), m21 = 2 * (qy * qz + qx * qw), m22 = 1 - 2 * (qx * qx + qy * qy);
            // M = Rz Rx Ry has m21 = sin x, (m20, m22) = cos x (-sin y, cos y), (m01, m11) = cos x (-sin z, cos z).
            double cosX = Math.Sqrt(m20 * m20 + m22 * m22);
            double x = Math.Atan2(m21, cosX), y, z;
            if (cosX > GimbalCos)
            {
                y = Math.Atan2(-m20, m22);
                z = Math.Atan2(-m01, m11);
            }
            else
            {
                // Locked: only z + y (or z - y) is defined; y = 0 leaves an error below GimbalCos radians.
                y = 0.0;
                z = Math.Atan2(m10, m00);
            }
            zDeg = z * RadToDeg;
            xDeg = x * RadToDeg;
            yDeg = y * RadToDeg;
        }

        static void WriteHierarchy(TextWriter w, in BodyShape shape, Span<int> order)
        {
            int count = 0;
            var sb = new StringBuilder(4096);
            sb.Append("HIERARCHY\n");
            AppendJoint(sb, shape, 0, 0, order, ref count);
            w.Write(sb.ToString());
        }

        static void AppendJoint(StringBuilder sb, in BodyShape shape, int joint, int depth, Span<int> order, ref int count)
        {
            order[count++] = joint;
            string pad = new string('\t', depth);
            sb.Append(pad).Append(joint == 0 ? "ROOT " : "JOINT ").Append(Skeleton.Name(joint)).Append('\n');
            sb.Append(pad).Append("{\n");
            AppendOffset(sb, pad + "\t", joint == 0 ? Vec3.Zero : shape[joint]);
            sb.Append(pad).Append(joint == 0
                ? "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                : "\tCHANNELS 3 Zrotation Xrotation Yrotation\n");
            bool hasChild = false;
            for (int c = joint + 1; c < Skeleton.JointCount; c++)
                if (Skeleton.Parent(c) == joint)
                {
                    hasChild = true;
                    AppendJoint(sb, shape, c, depth + 1, order, ref count);
                }
            if (!hasChild)
            {
                sb.Append(pad).Append("\tEnd Site\n").Append(pad).Append("\t{\n");
                AppendOffset(sb, pad + "\t\t", shape[joint] * 0.5f);
                sb.Append(pad).Append("\t}\n");
            }
            sb.Append(pad).Append("}\n");
        }

        static void AppendOffset(StringBuilder sb, string pad, Vec3 offset)
        {
            ToBvhPosition(offset, out double x, out double y, out double z);
            sb.Append(pad).Append("OFFSET ").Append(Num(x)).Append(' ').Append(Num(y)).Append(' ').Append(Num(z)).Append('\n');
        }

        static void WriteMotionHeader(TextWriter w, int frames, float fps)
        {
            double frameTime = fps > 0f && float.IsFinite(fps) ? 1.0 / fps : 1.0 / DefaultFps;
            w.Write("MOTION\nFrames: " + frames.ToString(CultureInfo.InvariantCulture) + "\nFrame Time: "
                + frameTime.ToString("0.#########", CultureInfo.InvariantCulture) + "\n");
        }

        static void WriteFrame(StringBuilder line, Vec3 root, ReadOnlySpan<Quat> local, ReadOnlySpan<int> order)
        {
            line.Clear();
            ToBvhPosition(root, out double px, out double py, out double pz);
            line.Append(Num(px)).Append(' ').Append(Num(py)).Append(' ').Append(Num(pz));
            for (int k = 0; k < order.Length; k++)
            {
                Quat q = local[order[k]];
                if (!q.IsFinite) q = Quat.Identity;
                ToBvhEulerZXY(q, out double z, out double x, out double y);
                line.Append(' ').Append(Num(z)).Append(' ').Append(Num(x)).Append(' ').Append(Num(y));
            }
        }

        // Values that print as zero are written as zero, so mirrored zeros do not fill the file with "-0.000000".
        static string Num(double v) => (Math.Abs(v) < 5e-7 ? 0.0 : v).ToString("F6", CultureInfo.InvariantCulture);
    }
}
