using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The analytical two-bone IK of model.md (decoding steps 4-5) for a chain parent a, mid b, child c.
    /// Step 4 ("orbit refinement") puts the mid joint on the circle of positions that keep both bone lengths, at the
    /// point closest to the network's predicted mid joint; step 5 turns the refined positions into local rotations
    /// <c>q = R_swing * R_twist</c> (HybrIK), the twist angles coming from the network. Static, allocation-free, and
    /// every output is finite for finite inputs (the fallbacks are documented per method).
    /// </summary>
    public static class LimbIK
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
        public static void ReachLimits(float upperLength, float lowerLength, in LimbSettings settings, out float min, out float max)
        {
            LimbSettings s = settings.Sanitized();
            float lu = upperLength, ll = lowerLength;
            float chordMaxBend = Chord(lu, ll, s.maxBendDegrees);
            float chordMinBend = Chord(lu, ll, s.minBendDegrees);
            min = MathF.Max(MathF.Max(MathF.Abs(lu - ll), MinReach), chordMaxBend);
            max = MathF.Min((lu + ll) * s.maxReach, chordMinBend);
        }

        /// <summary><c>clamp(distance, min, max)</c> with the upper end winning and a floor of <see cref="MinReach"/>.</summary>
        public static float ClampReach(float distance, float min, float max) =>
            MathF.Max(MathF.Min(MathF.Max(distance, min), max), MinReach);

        static float Chord(float lu, float ll, float bendDegrees)
        {
            float c = MathF.Cos(bendDegrees * (MathF.PI / 180f));
            return MathF.Sqrt(MathF.Max(lu * lu + ll * ll + 2f * lu * ll * c, 0f));
        }

        /// <summary>
        /// Step 4, orbit refinement. <paramref name="parentPosition"/> is P_a; <paramref name="restDirection"/> the
        /// limb's world direction used when the child target sits on the parent (<c>|d| &lt; 1e-6</c>; the decoder
        /// passes <c>G_parent(a) * o_b/|o_b|</c>); <paramref name="poleDirection"/> the bend direction used when the
        /// predicted mid joint lies on the parent-child axis. Outputs: <c>child' = P_a + r u</c> and
        /// <c>mid' = P_a + lu (u cos phi + v sin phi)</c> with r the clamped reach (<see cref="ReachLimits"/>),
        /// <c>cos phi = (lu² + r² - ll²) / (2 lu r)</c> clamped to [-1, 1], and v the unit part of
        /// <c>(mid - P_a)</c> perpendicular to u, else of the pole, else <see cref="Rotation.AnyPerpendicular"/>(u).
        /// A non-finite target is replaced by the rest pose of the limb (straight along restDirection, mid on it).
        /// </summary>
        public static void RefinePositions(Vec3 parentPosition, float upperLength, float lowerLength,
            Vec3 midTarget, Vec3 childTarget, Vec3 restDirection, Vec3 poleDirection, in LimbSettings settings,
            out Vec3 midPosition, out Vec3 childPosition)
        {
            float lu = upperLength, ll = lowerLength;
            Vec3 rest = Vec3.NormalizeOr(restDirection, Vec3.UnitY, DegenerateLength);
            if (!childTarget.IsFinite) childTarget = parentPosition + rest * (lu + ll);
            if (!midTarget.IsFinite) midTarget = parentPosition + rest * lu;

            ReachLimits(lu, ll, settings, out float rMin, out float rMax);
            Vec3 d = childTarget - parentPosition;
            float dl = d.Length;
            Vec3 u = dl >= DegenerateLength ? d / dl : rest;
            float r = ClampReach(dl, rMin, rMax);

            float cosPhi = lu > 0f ? (lu * lu + r * r - ll * ll) / (2f * lu * r) : 1f;
            cosPhi = Math.Clamp(cosPhi, -1f, 1f);
            float sinPhi = MathF.Sqrt(MathF.Max(1f - cosPhi * cosPhi, 0f));

            Vec3 v = PerpendicularPart(midTarget - parentPosition, u, out bool ok);
            if (!ok) v = PerpendicularPart(poleDirection, u, out ok);
            if (!ok) v = Rotation.AnyPerpendicular(u);

            midPosition = parentPosition + (u * cosPhi + v * sinPhi) * lu;
            childPosition = parentPosition + u * r;
        }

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
        public static Quat SwingTwistRotation(Vec3 restOffset, Vec3 localDirection, float twistAngle)
        {
            Quat swing = Rotation.FromToRotation(restOffset, localDirection);
            float t = float.IsFinite(twistAngle) ? twistAngle : 0f;
            return Quat.NormalizeSafe(swing * Rotation.FromAxisAngle(restOffset, t));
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
            Vec3 rest = gpp * Vec3.NormalizeOr(upperOffset, Vec3.UnitY, DegenerateLength);
            RefinePositions(parentPosition, lu, ll, midTarget, childTarget, rest, poleDirection, settings,
                out midPosition, out childPosition);

            Quat inv = Quat.Inverse(gpp);
            parentLocal = SwingTwistRotation(upperOffset, inv * (midPosition - parentPosition), twistParent);
            Quat ga = gpp * parentLocal;
            midLocal = SwingTwistRotation(lowerOffset, Quat.Inverse(ga) * (childPosition - midPosition), twistMid);
            // Report what forward kinematics produces, so callers never see a position off by a clamp.
            midPosition = parentPosition + ga * upperOffset;
            childPosition = midPosition + (ga * midLocal) * lowerOffset;
        }
    }
}
