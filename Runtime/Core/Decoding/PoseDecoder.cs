using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Turns a de-normalised sample x0 into a <see cref="BodyPose"/> (model.md, "Decoding and analytical limb IK",
    /// steps 1-6). This is the reference implementation; Training~/egomdm_train/sample.py mirrors it and
    /// Tests/Golden/decode.txt checks that they agree. Allocation-free, no exceptions for any input values.
    /// </summary>
    internal static class PoseDecoder
    {
        /// <summary>
        /// Decodes with the controllers' <see cref="DevicePose.isTracked"/> as the masks.
        /// See <see cref="Decode(ReadOnlySpan{float}, in CanonicalFrame, Vec3, Quat, bool, Vec3, Quat, bool, in BodyShape, in IkSettings, ref BodyPose)"/>.
        /// </summary>
        public static void Decode(ReadOnlySpan<float> x0, in CanonicalFrame frame, in DevicePose left, in DevicePose right,
            in BodyShape shape, in IkSettings settings, ref BodyPose pose)
        {
            Decode(x0, frame, left.position, left.rotation, left.isTracked, right.position, right.rotation, right.isTracked,
                shape, settings, ref pose);
        }

        /// <summary>
        /// Decodes with the head anchored to the HMD (step 2b, <see cref="IkSettings.headAnchorWeight"/>): the runtime's
        /// call. The HMD's position counts whether or not it is tracked (a headset holds its last pose); a non-finite
        /// HMD pose anchors nothing.
        /// </summary>
        public static void Decode(ReadOnlySpan<float> x0, in CanonicalFrame frame, in DevicePose hmd, in DevicePose left,
            in DevicePose right, in BodyShape shape, in IkSettings settings, ref BodyPose pose)
        {
            Vec3 head = HeadAnchor.HeadFromHmd(hmd.position, hmd.rotation, shape);
            Decode(x0, frame, left.position, left.rotation, left.isTracked, right.position, right.rotation, right.isTracked,
                head, shape, settings, ref pose);
        }

        /// <summary>Decodes one frame without a head anchor (the network's own head height); see the overload with
        /// <c>headTarget</c>.</summary>
        public static void Decode(ReadOnlySpan<float> x0, in CanonicalFrame frame,
            Vec3 leftPosition, Quat leftRotation, bool leftTracked,
            Vec3 rightPosition, Quat rightRotation, bool rightTracked,
            in BodyShape shape, in IkSettings settings, ref BodyPose pose)
        {
            Decode(x0, frame, leftPosition, leftRotation, leftTracked, rightPosition, rightRotation, rightTracked,
                new Vec3(float.NaN, float.NaN, float.NaN), shape, settings, ref pose);
        }

        /// <summary>
        /// Decodes one frame. Fallbacks, each keeping the output finite: entries of x0 that are not finite, or missing
        /// because x0 is shorter than 125, count as 0 (a zero rot6d block decodes to identity); a frame with a
        /// non-finite origin or rotation is rebuilt from its yaw (origin 0 if that is not finite either, yaw 0 if it is
        /// not finite); an invalid shape (<see cref="BodyShape.IsValid"/>) is replaced by <see cref="BodyShape.Default"/>;
        /// a controller whose position or rotation is not finite counts as untracked (masked); contact probabilities
        /// are clamped to [0, 1]; a non-finite <paramref name="headTarget"/> (the head joint from the HMD,
        /// <see cref="HeadAnchor.HeadFromHmd"/>) anchors nothing. IK settings are sanitised
        /// (<see cref="LimbSettings.Sanitized"/>, <see cref="IkSettings.SanitizedHeadAnchorWeight"/>).
        /// </summary>
        public static void Decode(ReadOnlySpan<float> x0, in CanonicalFrame frame,
            Vec3 leftPosition, Quat leftRotation, bool leftTracked,
            Vec3 rightPosition, Quat rightRotation, bool rightTracked,
            Vec3 headTarget, in BodyShape shape, in IkSettings settings, ref BodyPose pose)
        {
            Span<float> x = stackalloc float[SampleLayout.Size];
            int n = Math.Min(x0.Length, SampleLayout.Size);
            for (int i = 0; i < n; i++) x[i] = float.IsFinite(x0[i]) ? x0[i] : 0f;
            for (int i = n; i < SampleLayout.Size; i++) x[i] = 0f;

            frame.GetSanitized(out Vec3 origin, out Quat yRot);
            BodyShape body = shape.IsValid ? shape : BodyShape.Default;

            // Step 1-2: the pelvis in the world and every rot6d joint; limb rotations stay identity until the IK.
            Span<Quat> local = stackalloc Quat[Skeleton.JointCount];
            for (int j = 0; j < Skeleton.JointCount; j++) local[j] = Quat.Identity;
            for (int i = 0; i < SampleLayout.TorsoRotationCount; i++)
                local[SampleLayout.TorsoJoint(i)] = Rotation.FromRot6D(x.Slice(SampleLayout.TorsoRotation(i), 6));
            for (int i = 0; i < SampleLayout.EndRotationCount; i++)
                local[SampleLayout.EndJoint(i)] = Rotation.FromRot6D(x.Slice(SampleLayout.EndRotation(i), 6));
            local[0] = Quat.NormalizeSafe(yRot * local[0]);
            Vec3 p0 = origin + yRot * Read3(x, SampleLayout.PelvisPosition);

            Span<Vec3> pos = stackalloc Vec3[Skeleton.JointCount];
            Span<Quat> glob = stackalloc Quat[Skeleton.JointCount];
            ForwardKinematics.Compute(body, p0, Quat.Identity, local, pos, glob);

            // Step 2b, head anchor: the torso moves so that its head meets the HMD's. The legs keep their targets
            // (relative to the unmoved pelvis), so the knees take up the difference instead of the feet leaving or
            // entering the floor.
            Vec3 p0Legs = p0;
            float headWeight = settings.SanitizedHeadAnchorWeight;
            Vec3 headDelta = headTarget - pos[(int)Joint.Head];
            if (headWeight > 0f && headDelta.IsFinite)
            {
                // A translation of the root moves every joint by the same vector and leaves rotations alone.
                Vec3 shift = headDelta * headWeight;
                p0 = p0 + shift;
                for (int j = 0; j < Skeleton.JointCount; j++) pos[j] = pos[j] + shift;
            }

            bool leftOk = leftTracked && leftPosition.IsFinite && leftRotation.IsFinite;
            bool rightOk = rightTracked && rightPosition.IsFinite && rightRotation.IsFinite;

            // Steps 3-5 per limb. Limbs do not share joints and their roots (collars, pelvis) are already final.
            for (int l = 0; l < Skeleton.LimbCount; l++)
            {
                var limb = (Limb)l;
                int a = Skeleton.LimbParent(limb), b = Skeleton.LimbMid(limb), c = Skeleton.LimbChild(limb);
                int pa = Skeleton.Parent(a);
                LimbSettings st = settings.Get(limb).Sanitized(LimbSettings.DefaultFor(limb));
                Vec3 targetBase = Skeleton.IsArm(limb) ? p0 : p0Legs;
                Vec3 midTarget = targetBase + yRot * Read3(x, SampleLayout.RelativePosition(SampleLayout.RelativeIndexOf(b)));
                Vec3 childTarget = targetBase + yRot * Read3(x, SampleLayout.RelativePosition(SampleLayout.RelativeIndexOf(c)));
                Vec3 pole;
                if (Skeleton.IsArm(limb))
                {
                    int side = limb == Limb.LeftArm ? 0 : 1;
                    bool tracked = side == 0 ? leftOk : rightOk;
                    if (tracked && st.targetWeight > 0f)
                    {
                        Vec3 cp = side == 0 ? leftPosition : rightPosition;
                        Quat cr = Quat.NormalizeSafe(side == 0 ? leftRotation : rightRotation);
                        Vec3 fromController = cp + cr * Read3(x, SampleLayout.WristInControllerOf(side));
                        childTarget = childTarget + (fromController - childTarget) * st.targetWeight;
                    }
                    // Elbows bend backwards by default: -Z of the collar.
                    pole = glob[pa] * new Vec3(0f, 0f, -1f);
                }
                else
                {
                    // Knees bend forwards: +Z of the pelvis.
                    pole = glob[0] * Vec3.UnitZ;
                }
                int ta = SampleLayout.Twist(SampleLayout.TwistIndexOf(a));
                int tb = SampleLayout.Twist(SampleLayout.TwistIndexOf(b));
                float thetaA = MathF.Atan2(x[ta + 1], x[ta]);
                float thetaB = MathF.Atan2(x[tb + 1], x[tb]);
                LimbIK.Solve(pos[a], glob[pa], body[b], body[c], midTarget, childTarget, pole, thetaA, thetaB, st,
                    out Quat qa, out Quat qb, out _, out _);
                local[a] = qa;
                local[b] = qb;
            }

            // Step 6: feet stay identity (they are leaves); final positions by FK, so every bone keeps its length.
            ForwardKinematics.Compute(body, p0, Quat.Identity, local, pos, glob);
            pose.rootPosition = p0;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                pose.SetLocal(j, local[j]);
                pose.SetPosition(j, pos[j]);
                pose.SetGlobalRotation(j, glob[j]);
            }
            for (int i = 0; i < SampleLayout.ContactCount; i++)
                pose.SetContact(i, Math.Clamp(x[SampleLayout.Contacts + i], 0f, 1f));
        }

        static Vec3 Read3(ReadOnlySpan<float> x, int start) => new Vec3(x[start], x[start + 1], x[start + 2]);
    }
}
