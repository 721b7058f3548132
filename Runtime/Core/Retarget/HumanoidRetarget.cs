using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Puts the body model's pose on a humanoid avatar with any bone axes and proportions. Calibrated once from
    /// the avatar's own rest pose: for each joint the bind rotation <c>C_j = F_b * inv(F_a) * A_j</c> takes the body
    /// model's rest bone frame <c>F_b = Frame(restDirection, hint)</c> (body-model.md) onto the avatar's rest bone
    /// frame <c>F_a = Frame(direction to the avatar's child bone, hint)</c> and the avatar bone's rest rotation
    /// <c>A_j</c>; per frame the avatar bone's rotation is <c>G_j * C_j</c>, so its direction to its child is the
    /// body's (any rest pose: T, A or arms down) and its twist follows the body's forward hint. The avatar faces
    /// +Z in its root space with its floor at y = 0 (Unity's humanoid convention). Bones the avatar lacks are
    /// folded: a bone whose child is missing aims at the next present descendant where the body puts it, and a
    /// bone without a child keeps its rest rotation relative to its avatar parent's correspondence. Apply is
    /// allocation-free and exception-free over blittable data (Burst).
    /// </summary>
    [Serializable]
    public unsafe struct HumanoidRetarget
    {
        fixed float _bind[Skeleton.JointCount * 4];
        fixed sbyte _child[Skeleton.JointCount];
        fixed byte _present[Skeleton.JointCount];
        float _avatarHeight, _hipsHeight, _floor;

        /// <summary>
        /// The avatar's height as the body model measures one (body-model.md): its Head bone above its floor plus
        /// <see cref="BodyShape.HeightMargin"/>. The floor is the lower toe joint when both toes exist (as the body
        /// model's), else the avatar root (y = 0).
        /// </summary>
        public readonly float AvatarHeight => _avatarHeight;

        /// <summary>The avatar's hips above its floor in the rest pose (m).</summary>
        public readonly float HipsHeight => _hipsHeight;

        public readonly bool Has(int joint) => (uint)joint < Skeleton.JointCount && _present[joint] != 0;

        /// <summary>The joint whose bone the avatar's bone <paramref name="joint"/> points at (the next present bone
        /// along the main-child chain), -1 when it has none.</summary>
        public readonly int AvatarChild(int joint) => (uint)joint < Skeleton.JointCount ? _child[joint] : -1;

        /// <summary>The nearest present ancestor: the avatar bone's parent in the retargeted hierarchy (-1 for the hips).</summary>
        public readonly int AvatarParent(int joint)
        {
            if ((uint)joint >= Skeleton.JointCount) return -1;
            int p = Skeleton.Parent(joint);
            while (p >= 0 && _present[p] == 0) p = Skeleton.Parent(p);
            return p;
        }

        /// <summary>
        /// Calibrates from the avatar's rest pose. False with <paramref name="error"/> naming the bone when a
        /// required bone (Hips, legs, feet, spine, head, arms, hands) is missing, a value is not finite or a bone has
        /// no length.
        /// </summary>
        public static bool TryCreate(in AvatarRestPose rest, out HumanoidRetarget retarget, out string error)
        {
            retarget = default;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                if (!rest.Has(j))
                {
                    if (AvatarRestPose.IsOptional(j)) continue;
                    error = $"the avatar has no {HumanoidMap.BoneName(j)} bone; a humanoid needs Hips, both legs (UpperLeg, LowerLeg), feet, Spine, Head, both arms (UpperArm, LowerArm) and hands (Chest, UpperChest, Neck, Shoulders and Toes are optional).";
                    return false;
                }
                Vec3 p = rest.Position(j);
                Quat q = rest.Rotation(j);
                if (!p.IsFinite || !q.IsFinite || !(q.LengthSquared > 1e-12f))
                {
                    error = $"the avatar's {HumanoidMap.BoneName(j)} bone has a non-finite position or an invalid rotation in its rest pose.";
                    return false;
                }
            }

            var r = new HumanoidRetarget();
            Span<Quat> correspondence = stackalloc Quat[Skeleton.JointCount];
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                correspondence[j] = Quat.Identity;
                r._child[j] = -1;
                if (!rest.Has(j)) continue;
                r._present[j] = 1;
                int c = Skeleton.MainChild(j);
                while (c >= 0 && !rest.Has(c)) c = Skeleton.MainChild(c);
                r._child[j] = (sbyte)c;
                Quat a = Quat.NormalizeSafe(rest.Rotation(j));
                Quat bind;
                if (c >= 0)
                {
                    Vec3 toChild = rest.Position(c) - rest.Position(j);
                    if (!(toChild.Length >= 1e-4f))
                    {
                        error = $"the avatar's {HumanoidMap.BoneName(j)} and {HumanoidMap.BoneName(c)} bones are at the same place in its rest pose: the bone has no direction.";
                        retarget = default;
                        return false;
                    }
                    Vec3 hint = Skeleton.FrameHint(j);
                    Quat fb = Rotation.FrameRotation(Skeleton.RestDirection(j), hint);
                    Quat fa = Rotation.FrameRotation(toChild, hint);
                    correspondence[j] = Quat.NormalizeSafe(fb * Quat.Inverse(fa));
                    bind = correspondence[j] * a;
                }
                else
                {
                    int p = Skeleton.Parent(j);
                    while (p >= 0 && !rest.Has(p)) p = Skeleton.Parent(p);
                    bind = (p >= 0 ? correspondence[p] : Quat.Identity) * a;
                }
                r.SetBind(j, Quat.NormalizeSafe(bind));
            }

            bool toes = rest.Has((int)Joint.LeftFoot) && rest.Has((int)Joint.RightFoot);
            r._floor = toes ? MathF.Min(rest.Position((int)Joint.LeftFoot).y, rest.Position((int)Joint.RightFoot).y) : 0f;
            r._avatarHeight = rest.Position((int)Joint.Head).y - r._floor + BodyShape.HeightMargin;
            r._hipsHeight = rest.Position((int)Joint.Pelvis).y - r._floor;
            if (!(r._hipsHeight > 0.05f) || !(r._avatarHeight > r._hipsHeight))
            {
                error = $"the avatar's Hips are {r._hipsHeight:0.###} m above its floor and its Head {r._avatarHeight - BodyShape.HeightMargin:0.###} m: the rest pose does not stand upright on y = 0 in the avatar root's space.";
                retarget = default;
                return false;
            }
            retarget = r;
            error = null;
            return true;
        }

        void SetBind(int j, Quat q)
        {
            _bind[4 * j] = q.x; _bind[4 * j + 1] = q.y; _bind[4 * j + 2] = q.z; _bind[4 * j + 3] = q.w;
        }

        /// <summary>The calibrated bind rotation of a joint (identity for an absent one).</summary>
        public readonly Quat Bind(int j) =>
            Has(j) ? new Quat(_bind[4 * j], _bind[4 * j + 1], _bind[4 * j + 2], _bind[4 * j + 3]) : Quat.Identity;

        /// <summary>
        /// Per frame: the avatar's bone rotations (avatar root space, one per joint; absent bones get identity) and
        /// the hips position in the avatar root's space, so that the avatar takes the pose with its feet on the floor.
        /// <see cref="RetargetMode.ScaleAvatarToUser"/>: the avatar root is to be scaled by
        /// <paramref name="avatarScale"/>, the ratio of the user's and the avatar's height spans (height minus
        /// <see cref="BodyShape.HeightMargin"/>, as the trainer scales bodies); the hips land on the user's pelvis.
        /// <see cref="RetargetMode.KeepAvatarProportions"/>: scale 1, the hips' height is the pelvis's scaled by the
        /// ratio of the avatar's and the user's hips height (leg length). Either way the root-space hips height is
        /// <c>floor + pelvis.y * avatarHips / userHips</c> and its horizontal position <c>pelvis.xz / scale</c>,
        /// with the avatar root placed at the tracking space's origin and turned like it (<see cref="AvatarPlacement"/>
        /// moves the root under the hips and gives the hips' tracking-space position). Spans shorter than 22 get what fits.
        /// </summary>
        public readonly void Apply(in BodyPose pose, in BodyShape user, RetargetMode mode, Span<Quat> boneRotations,
            out Vec3 hipsPosition, out float avatarScale)
        {
            int n = Math.Min(boneRotations.Length, Skeleton.JointCount);
            for (int j = 0; j < n; j++)
            {
                if (_present[j] == 0) { boneRotations[j] = Quat.Identity; continue; }
                Quat g = Quat.NormalizeSafe(pose.GlobalRotation(j));
                int c = _child[j];
                if (c >= 0 && c != Skeleton.MainChild(j))
                {
                    // The body's bones between j and c are missing on the avatar: aim j's bone at where the body puts c.
                    Vec3 toChild = pose.Position(c) - pose.Position(j);
                    g = Quat.NormalizeSafe(Rotation.FromToRotation(g * Skeleton.RestDirection(j), toChild) * g);
                }
                boneRotations[j] = Quat.NormalizeSafe(g * Bind(j));
            }

            BodyShape shape = user.IsValid ? user : BodyShape.Default;
            float userHips = -MathF.Min(shape.RestPosition((int)Joint.LeftFoot).y, shape.RestPosition((int)Joint.RightFoot).y);
            if (!(userHips > 0.05f)) userHips = -BodyShape.Default.RestPosition((int)Joint.LeftFoot).y;
            float span = shape.Height - BodyShape.HeightMargin;
            float avatarSpan = _avatarHeight - BodyShape.HeightMargin;
            avatarScale = mode == RetargetMode.ScaleAvatarToUser && avatarSpan > 0f ? span / avatarSpan : 1f;
            if (!(avatarScale > 0f) || float.IsInfinity(avatarScale)) avatarScale = 1f;
            Vec3 pelvis = pose.Position((int)Joint.Pelvis);
            hipsPosition = new Vec3(pelvis.x / avatarScale, _floor + pelvis.y * (_hipsHeight / userHips), pelvis.z / avatarScale);
        }
    }
}
