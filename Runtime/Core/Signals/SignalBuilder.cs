using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Builds one tick's 69-float condition vector (signals.md) from the three device poses at that tick, keeping
    /// the previous tick's poses for the velocities. A blittable value with no allocation: keep it in a field.
    /// <para>Fallbacks: a non-finite or zero rotation counts as identity; a controller with a non-finite position
    /// counts as untracked; a non-finite HMD position holds the previous tick's (the origin before any);
    /// non-finite body features become 0. So the output is always finite.</para>
    /// </summary>
    [Serializable]
    internal struct SignalBuilder
    {
        Vec3 _prevPosition0, _prevPosition1, _prevPosition2;
        Quat _prevRotation0, _prevRotation1, _prevRotation2;
        bool _prevTracked1, _prevTracked2;
        bool _hasPrevious;

        /// <summary>Whether the next <see cref="Build"/> has a previous tick to difference against.</summary>
        public bool HasPrevious => _hasPrevious;

        /// <summary>Next tick is treated as the first: velocities 0 (a teleport, a pause, a new session).</summary>
        public void Reset() => _hasPrevious = false;

        /// <summary>
        /// Writes the condition for this tick into <paramref name="cond"/> (at least 69 floats) and returns the
        /// tick's canonical frame (needed to decode the model's output). <paramref name="body"/> holds the 22
        /// body features (height, L_1..L_21); missing entries are written as 0.
        /// </summary>
        public void Build(in DevicePose head, in DevicePose left, in DevicePose right, ReadOnlySpan<float> body,
            Span<float> cond, out CanonicalFrame frame)
        {
            Quat rh = Quat.NormalizeSafe(head.rotation);
            Quat rl = Quat.NormalizeSafe(left.rotation);
            Quat rr = Quat.NormalizeSafe(right.rotation);
            Vec3 ph = head.position.IsFinite ? head.position : (_hasPrevious ? _prevPosition0 : Vec3.Zero);
            bool tl = left.isTracked && left.position.IsFinite;
            bool tr = right.isTracked && right.position.IsFinite;
            Vec3 pl = tl ? left.position : Vec3.Zero;
            Vec3 pr = tr ? right.position : Vec3.Zero;

            frame = CanonicalFrame.FromHmd(ph, rh);
            cond = cond.Slice(0, ConditionLayout.Size);

            Write3(cond, ConditionLayout.HeadPosition, frame.ToCanonicalPoint(ph));
            Rotation.ToRot6D(frame.ToCanonical(rh), cond.Slice(ConditionLayout.HeadRot6D, 6));
            Write3(cond, ConditionLayout.HeadLinearVelocity,
                _hasPrevious ? LinearVelocity(frame, ph, _prevPosition0) : Vec3.Zero);
            Write3(cond, ConditionLayout.HeadAngularVelocity,
                _hasPrevious ? AngularVelocity(frame, rh, _prevRotation0) : Vec3.Zero);

            Rotation.ToRot6D(frame.ToCanonical(rl), cond.Slice(ConditionLayout.LeftRot6D, 6));
            Write3(cond, ConditionLayout.LeftAngularVelocity,
                _hasPrevious ? AngularVelocity(frame, rl, _prevRotation1) : Vec3.Zero);
            Rotation.ToRot6D(frame.ToCanonical(rr), cond.Slice(ConditionLayout.RightRot6D, 6));
            Write3(cond, ConditionLayout.RightAngularVelocity,
                _hasPrevious ? AngularVelocity(frame, rr, _prevRotation2) : Vec3.Zero);

            Write3(cond, ConditionLayout.LeftPosition, tl ? frame.ToCanonicalPoint(pl) : Vec3.Zero);
            Write3(cond, ConditionLayout.LeftLinearVelocity,
                tl && _hasPrevious && _prevTracked1 ? LinearVelocity(frame, pl, _prevPosition1) : Vec3.Zero);
            Write3(cond, ConditionLayout.RightPosition, tr ? frame.ToCanonicalPoint(pr) : Vec3.Zero);
            Write3(cond, ConditionLayout.RightLinearVelocity,
                tr && _hasPrevious && _prevTracked2 ? LinearVelocity(frame, pr, _prevPosition2) : Vec3.Zero);

            cond[ConditionLayout.LeftMask] = tl ? 1f : 0f;
            cond[ConditionLayout.RightMask] = tr ? 1f : 0f;

            for (int i = 0; i < ConditionLayout.BodySize; i++)
            {
                float v = i < body.Length ? body[i] : 0f;
                cond[ConditionLayout.BodyStart + i] = float.IsFinite(v) ? v : 0f;
            }

            _prevPosition0 = ph; _prevPosition1 = pl; _prevPosition2 = pr;
            _prevRotation0 = rh; _prevRotation1 = rl; _prevRotation2 = rr;
            _prevTracked1 = tl; _prevTracked2 = tr;
            _hasPrevious = true;
        }

        static void Write3(Span<float> dst, int offset, Vec3 v)
        {
            dst[offset] = v.x; dst[offset + 1] = v.y; dst[offset + 2] = v.z;
        }

        // The difference is taken in double: dividing by dt = 1/60 magnifies float rounding of metre-scale positions.
        static Vec3 LinearVelocity(in CanonicalFrame frame, Vec3 p, Vec3 prev)
        {
            var world = new Vec3(
                (float)(((double)p.x - prev.x) * TickClock.Rate),
                (float)(((double)p.y - prev.y) * TickClock.Rate),
                (float)(((double)p.z - prev.z) * TickClock.Rate));
            return frame.ToCanonicalVector(world);
        }

        /// <summary>
        /// signals.md: q = R_t * conj(R_{t-1}) (world), made w &gt;= 0, omega = axis * angle / dt with
        /// angle = 2 atan2(|q.xyz|, q.w), 0 when |q.xyz| &lt; 1e-12; then into the canonical frame.
        /// The relative rotation is formed in double because small per-tick angles are what the velocity measures.
        /// </summary>
        static Vec3 AngularVelocity(in CanonicalFrame frame, Quat r, Quat prev)
        {
            // r * conj(prev), Hamilton product in double.
            double ax = r.x, ay = r.y, az = r.z, aw = r.w;
            double bx = -prev.x, by = -prev.y, bz = -prev.z, bw = prev.w;
            double qx = aw * bx + ax * bw + ay * bz - az * by;
            double qy = aw * by - ax * bz + ay * bw + az * bx;
            double qz = aw * bz + ax * by - ay * bx + az * bw;
            double qw = aw * bw - ax * bx - ay * by - az * bz;
            if (qw < 0.0) { qx = -qx; qy = -qy; qz = -qz; qw = -qw; }
            double s = System.Math.Sqrt(qx * qx + qy * qy + qz * qz);
            if (s < 1e-12) return Vec3.Zero;
            double scale = 2.0 * System.Math.Atan2(s, qw) / s * TickClock.Rate;
            return frame.ToCanonicalVector(new Vec3((float)(qx * scale), (float)(qy * scale), (float)(qz * scale)));
        }
    }
}
