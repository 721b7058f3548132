using System;
using System.Runtime.CompilerServices;

namespace EgoMDM.Core
{
    /// <summary>
    /// The analytical two-bone IK of model.md (decoding steps 4-5) for a chain parent a, mid b, child c.
    /// Step 4 ("orbit refinement") puts the mid joint on the circle of positions that keep both bone lengths, at the
    /// point closest to the network's predicted mid joint; step 5 turns the refined positions into local rotations
    /// <c>q = R_swing * R_twist</c> (HybrIK), the twist angles coming from the network. Static, allocation-free, and
    /// every output is finite for finite inputs (the fallbacks are documented per method).
    /// </summary>
    internal static class LimbIK
    {
        /// <summary>Shortest reach the solver allows (m); keeps cos(phi) defined.</summary>
        public const float MinReach = 1e-4f;
        /// <summary>Below this length a direction counts as degenerate (m).</summary>
        public const float DegenerateLength = 1e-6f;

        /// <summary>
        /// Reach interval of a limb: <c>[max(|lu-ll|, 1e-4, chord(maxBend)), min((lu+ll) * maxReach, chord(minBend))]</c>
        /// with <c>chord(beta) = sqrt(lu² + ll² + 2 lu ll cos beta)</c>, the parent-child distance at bend beta.
        /// Settings are sanitised first. When the lower end exceeds the upper end the reach is the upper end
        /// (floored at <see cref="MinReach"/>).
        /// </summary>
        public static void ReachLimits(float upperLength, float lowerLength, in LimbSettings settings, out float min, out float max) =>
            SanitizedReachLimits(upperLength, lowerLength, settings.Sanitized(), out min, out max);

        /// <summary><see cref="ReachLimits"/> for settings that are already sanitised.</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void SanitizedReachLimits(float lu, float ll, in LimbSettings s, out float min, out float max)
        {
            float chordMaxBend = Chord(lu, ll, s.maxBendDegrees);
            float chordMinBend = Chord(lu, ll, s.minBendDegrees);
            min = MathF.Max(MathF.Max(MathF.Abs(lu - ll), MinReach), chordMaxBend);
            max = MathF.Min((lu + ll) * s.maxReach, chordMinBend);
        }

        /// <summary><c>clamp(distance, min, max)</c> with the upper end winning and a floor of <see cref="MinReach"/>.</summary>
        public static float ClampReach(float distance, float min, float max) =>
            MathF.Max(MathF.Min(MathF.Max(distance, min), max), MinReach);

        /// <summary>
        /// The soft reach: <paramref name="distance"/> itself up to <c>max - w</c>, then
        /// <c>max - w + w (1 - exp((max - w - distance) / w))</c>, which leaves that point with slope 1 and approaches
        /// <paramref name="max"/> without reaching it. <c>w</c> = <paramref name="softLength"/> (m); w &lt;= 0 or
        /// non-finite returns the distance (the hard cap then applies alone). Why: at full extension the mid joint's
        /// offset from the limb's axis goes as the square root of the slack, so the last millimetres of reach move it
        /// by centimetres; easing them in bounds that gain.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float SoftReach(float distance, float max, float softLength)
        {
            if (!(softLength > 0f) || !float.IsFinite(softLength)) return distance;
            float start = max - softLength;
            if (!(distance > start)) return distance;
            return start + softLength * (1f - MathF.Exp((start - distance) / softLength));
        }

        /// <summary>MathF.Cos(175 degrees): the default largest bend.</summary>
        const float CosDefaultMaxBend = -0.99619466f;

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static float Chord(float lu, float ll, float bendDegrees)
        {
            float c = CosDegrees(bendDegrees);
            return MathF.Sqrt(MathF.Max(lu * lu + ll * ll + 2f * lu * ll * c, 0f));
        }

        /// <summary>
        /// Nearly every limb runs with the default bends (0 and 175 degrees), whose cosines are constants: this spares
        /// two trigonometric calls per limb and frame. The constants equal what MathF.Cos returns for them.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static float CosDegrees(float degrees)
        {
            if (degrees == 0f) return 1f;
            if (degrees == LimbSettings.DefaultMaxBendDegrees) return CosDefaultMaxBend;
            if (degrees == 180f) return -1f;
            return MathF.Cos(degrees * (MathF.PI / 180f));
        }

        /// <summary>
        /// Step 4, orbit refinement. <paramref name="parentPosition"/> is P_a; <paramref name="restDirection"/> the
        /// limb's world direction used when the child target sits on the parent (<c>|d| &lt; 1e-6</c>; the decoder
        /// passes <c>G_parent(a) * o_b/|o_b|</c>); <paramref name="poleDirection"/> the bend direction used when the
        /// predicted mid joint lies on the parent-child axis. Outputs: <c>child' = P_a + r u</c> and
        /// <c>mid' = P_a + lu (u cos phi + v sin phi)</c> with r the soft (<see cref="SoftReach"/>, w = softness (lu + ll))
        /// then clamped reach (<see cref="ReachLimits"/>),
        /// <c>cos phi = (lu² + r² - ll²) / (2 lu r)</c> clamped to [-1, 1], and v the unit part of
        /// <c>(mid - P_a)</c> perpendicular to u, else of the pole, else <see cref="Rotation.AnyPerpendicular"/>(u).
        /// A non-finite target is replaced by the rest pose of the limb (straight along restDirection, mid on it).
        /// </summary>
        public static void RefinePositions(Vec3 parentPosition, float upperLength, float lowerLength,
            Vec3 midTarget, Vec3 childTarget, Vec3 restDirection, Vec3 poleDirection, in LimbSettings settings,
            out Vec3 midPosition, out Vec3 childPosition)
        {
            Orbit(parentPosition, upperLength, lowerLength, midTarget, childTarget, restDirection, poleDirection,
                settings, out Vec3 u, out float r, out Vec3 midOffset);
            midPosition = parentPosition + midOffset;
            childPosition = parentPosition + u * r;
        }

        /// <summary>
        /// <see cref="RefinePositions"/> relative to the parent: the unit direction u, the clamped reach r and
        /// <c>mid' - P_a</c>, shared by RefinePositions and Solve so that Solve can skip the rest direction.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static void Orbit(Vec3 parentPosition, float lu, float ll, Vec3 midTarget, Vec3 childTarget,
            Vec3 restDirection, Vec3 poleDirection, in LimbSettings settings, out Vec3 u, out float r, out Vec3 midOffset)
        {
            // The rest direction matters only for bad targets or a target on the parent: normalise it only then
            // (Solve passes it only then).
            if (!childTarget.IsFinite) childTarget = parentPosition + Rest(restDirection) * (lu + ll);
            if (!midTarget.IsFinite) midTarget = parentPosition + Rest(restDirection) * lu;

            LimbSettings s = settings.Sanitized();
            SanitizedReachLimits(lu, ll, s, out float rMin, out float rMax);
            Vec3 d = childTarget - parentPosition;
            float dl = d.Length;
            u = dl >= DegenerateLength ? d / dl : Rest(restDirection);
            r = ClampReach(SoftReach(dl, rMax, s.softness * (lu + ll)), rMin, rMax);

            // phi is never needed as an angle: cos phi from the law of cosines, sin phi >= 0 from it.
            float cosPhi = lu > 0f ? (lu * lu + r * r - ll * ll) / (2f * lu * r) : 1f;
            cosPhi = Math.Clamp(cosPhi, -1f, 1f);
            float sinPhi = MathF.Sqrt(MathF.Max(1f - cosPhi * cosPhi, 0f));

            Vec3 v = PerpendicularPart(midTarget - parentPosition, u, out bool ok);
            if (!ok) v = PerpendicularPart(poleDirection, u, out ok);
            if (!ok) v = Rotation.AnyPerpendicular(u);

            midOffset = (u * cosPhi + v * sinPhi) * lu;
        }

        static Vec3 Rest(Vec3 restDirection) => Vec3.NormalizeOr(restDirection, Vec3.UnitY, DegenerateLength);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static Vec3 PerpendicularPart(Vec3 w, Vec3 unitAxis, out bool ok)
        {
            if (!w.IsFinite) { ok = false; return Vec3.Zero; }
            Vec3 p = w - unitAxis * Vec3.Dot(w, unitAxis);
            float l = p.Length;
            ok = l >= DegenerateLength;
            return ok ? p / l : Vec3.Zero;
        }

        /// <summary>
        /// Step 5 for one joint: the local rotation <c>R_swing * R_twist(l0, theta)</c> where R_swing is the minimal
        /// arc taking the rest offset <paramref name="restOffset"/> (l0) onto <paramref name="localDirection"/> (l)
        /// (<see cref="Rotation.FromToRotation"/>: identity when aligned or degenerate, a half turn about a fixed
        /// perpendicular when antiparallel) and R_twist the rotation by theta about l0.
        /// </summary>
        public static Quat SwingTwistRotation(Vec3 restOffset, Vec3 localDirection, float twistAngle) =>
            SwingTwist(restOffset, restOffset.Length, localDirection, twistAngle, exact: true);

        /// <summary>
        /// <see cref="SwingTwistRotation"/> with the rest offset's length known (the bone length Solve has already),
        /// so neither the swing nor the twist axis measures it again. With <paramref name="exact"/> every other
        /// operation is the one <see cref="Rotation.FromToRotation"/> and <see cref="Rotation.FromAxisAngle"/>
        /// perform, in the same order, so the result is bit-identical to theirs. Without it the swing is left
        /// unnormalised (the product is normalised once) and cos of a small half twist angle comes from its sine:
        /// the same rotation to rounding (~1e-7) for one square root and division less and no cos call.
        /// </summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        static Quat SwingTwist(Vec3 from, float fromLength, Vec3 to, float twistAngle, bool exact)
        {
            Quat swing = Quat.Identity;
            if (from.IsFinite && to.IsFinite && fromLength >= DegenerateLength)
            {
                float toLength = to.Length;
                if (toLength >= DegenerateLength)
                {
                    Vec3 a = from / fromLength, b = to / toLength;
                    float dot = Vec3.Dot(a, b);
                    if (dot < -1f + 1e-6f)
                    {
                        Vec3 axis = Rotation.AnyPerpendicular(a);
                        swing = new Quat(axis.x, axis.y, axis.z, 0f);
                    }
                    else
                    {
                        // Half-vector form: (a x b, 1 + a.b) is the swing quaternion scaled by 2 cos(angle/2).
                        Vec3 c = Vec3.Cross(a, b);
                        swing = new Quat(c.x, c.y, c.z, 1f + dot);
                        if (exact) swing = Quat.NormalizeSafe(swing);
                    }
                }
            }
            Quat twist = Quat.Identity;
            if (fromLength > 1e-12f && float.IsFinite(fromLength))
            {
                float half = float.IsFinite(twistAngle) ? 0.5f * twistAngle : 0f;
                float sin = MathF.Sin(half);
                // Below a quarter turn cos(half) > 0.7, where sqrt(1 - sin^2) loses no precision.
                float cos = !exact && MathF.Abs(half) <= 0.7853981f ? MathF.Sqrt(1f - sin * sin) : MathF.Cos(half);
                Vec3 axis = from / fromLength;
                twist = new Quat(axis.x * sin, axis.y * sin, axis.z * sin, cos);
            }
            return Quat.NormalizeSafe(swing * twist);
        }

        /// <summary>
        /// Steps 4-5 for a whole limb. Inputs: P_a, G_parent(a) (the global rotation of a's parent), the rest offsets
        /// o_b and o_c, world targets for b and c, the pole direction, the twist angles of a and b (radians) and the
        /// settings. Outputs the local rotations q_a, q_b and the positions forward kinematics gives b and c with them
        /// (equal to mid' and child' of <see cref="RefinePositions"/> to float precision whenever the reach interval is
        /// not empty; both bone lengths are exact by construction). Fallbacks: a non-finite parent position counts as
        /// the origin, a non-finite or zero parent rotation as identity; a bone offset that is not finite or shorter
        /// than <see cref="BodyShape.MinBoneLength"/> gives identity rotations with both positions at the parent.
        /// </summary>
        public static void Solve(Vec3 parentPosition, Quat parentParentRotation, Vec3 upperOffset, Vec3 lowerOffset,
            Vec3 midTarget, Vec3 childTarget, Vec3 poleDirection, float twistParent, float twistMid,
            in LimbSettings settings, out Quat parentLocal, out Quat midLocal, out Vec3 midPosition, out Vec3 childPosition)
        {
            Quat gpp = Quat.NormalizeSafe(parentParentRotation);
            if (!parentPosition.IsFinite) parentPosition = Vec3.Zero;
            float lu = upperOffset.Length, ll = lowerOffset.Length;
            if (!(lu >= BodyShape.MinBoneLength) || !(ll >= BodyShape.MinBoneLength) || !float.IsFinite(lu) || !float.IsFinite(ll))
            {
                parentLocal = Quat.Identity;
                midLocal = Quat.Identity;
                midPosition = parentPosition;
                childPosition = parentPosition;
                return;
            }
            // The rest direction is used only for a non-finite target or one on the parent (|d| < 1e-6): skip it
            // otherwise. The test is a cheap superset of Orbit's (|d|^2 against a four times larger bound).
            Vec3 rest = Vec3.Zero;
            if (!childTarget.IsFinite || !midTarget.IsFinite || !((childTarget - parentPosition).LengthSquared >= 4e-12f))
                rest = gpp * (upperOffset / lu);
            Orbit(parentPosition, lu, ll, midTarget, childTarget, rest, poleDirection, settings,
                out Vec3 u, out float r, out Vec3 midOffset);

            // Directions between the world positions, as before, not the offsets themselves: mid' - P_a rounds
            // differently from midOffset, and the golden cases sit within 2% of their 1e-5 tolerance.
            Vec3 mid = parentPosition + midOffset, child = parentPosition + u * r;
            Quat inv = Quat.Inverse(gpp);
            // q_a is computed bit-exactly: the mid joint's swing depends on it, and near a half turn (1 + a.b
            // cancelling) that swing amplifies any change of rounding in q_a far beyond 1e-6. q_b feeds only
            // forward kinematics, where a rounding-level change stays one, so it takes the cheaper form.
            parentLocal = SwingTwist(upperOffset, lu, inv * (mid - parentPosition), twistParent, exact: true);
            Quat ga = gpp * parentLocal;
            midLocal = SwingTwist(lowerOffset, ll, Quat.Inverse(ga) * (child - mid), twistMid, exact: false);
            // Report what forward kinematics produces, so callers never see a position off by a clamp.
            midPosition = parentPosition + ga * upperOffset;
            childPosition = midPosition + (ga * midLocal) * lowerOffset;
        }
    }
}
