using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// A body's rest skeleton (body-model.md): for every joint its rest offset from the parent in the parent's frame
    /// (metres, T-pose facing +Z); <c>o_0 = 0</c>. A blittable fixed-size struct so it can be copied into Burst jobs.
    /// </summary>
    [Serializable]
    public unsafe struct BodyShape
    {
        /// <summary>Number of floats in <see cref="WriteConditionFeatures"/>: height then L_1..L_21.</summary>
        public const int ConditionFeatureCount = 22;
        /// <summary>Crown above the head joint plus toe joint above the floor (body-model.md, "Height").</summary>
        public const float HeightMargin = 0.10f;
        /// <summary>Shortest bone the IK and the decoder accept; see <see cref="IsValid"/>.</summary>
        public const float MinBoneLength = 1e-4f;

        fixed float _offsets[Skeleton.JointCount * 3];

        /// <summary>Rest offset of a joint from its parent, in the parent's frame.</summary>
        public Vec3 this[int joint]
        {
            readonly get => new Vec3(_offsets[3 * joint], _offsets[3 * joint + 1], _offsets[3 * joint + 2]);
            set { _offsets[3 * joint] = value.x; _offsets[3 * joint + 1] = value.y; _offsets[3 * joint + 2] = value.z; }
        }

        public readonly Vec3 Offset(int joint) => this[joint];

        /// <summary>Bone length <c>L_j = |o_j|</c> (0 for the pelvis).</summary>
        public readonly float BoneLength(int joint) => this[joint].Length;

        /// <summary>Joint position in the rest pose with the pelvis at the origin.</summary>
        public readonly Vec3 RestPosition(int joint)
        {
            Vec3 p = Vec3.Zero;
            for (int j = joint; j > 0; j = Skeleton.Parent(j)) p += this[j];
            return p;
        }

        /// <summary>Height = head.y - min(L_foot.y, R_foot.y) in the rest pose + <see cref="HeightMargin"/>.</summary>
        public readonly float Height =>
            RestPosition((int)Joint.Head).y
            - MathF.Min(RestPosition((int)Joint.LeftFoot).y, RestPosition((int)Joint.RightFoot).y) + HeightMargin;

        /// <summary>
        /// True when every offset is finite, <c>o_0 = 0</c> and every bone is at least <see cref="MinBoneLength"/>.
        /// The decoder substitutes <see cref="Default"/> for an invalid shape.
        /// </summary>
        public readonly bool IsValid
        {
            get
            {
                if (this[0].LengthSquared != 0f) return false;
                for (int j = 1; j < Skeleton.JointCount; j++)
                {
                    Vec3 o = this[j];
                    if (!o.IsFinite || !(o.Length >= MinBoneLength)) return false;
                }
                return true;
            }
        }

        /// <summary>The model's body condition: height, then the bone lengths L_1..L_21 (signals.md, cond 47..68).</summary>
        public readonly void WriteConditionFeatures(Span<float> dst22)
        {
            dst22[0] = Height;
            for (int j = 1; j < Skeleton.JointCount; j++) dst22[j] = BoneLength(j);
        }

        /// <summary>Writes the 66 offset floats, joint after joint (x, y, z).</summary>
        public readonly void WriteOffsets(Span<float> dst66)
        {
            for (int i = 0; i < Skeleton.JointCount * 3; i++) dst66[i] = _offsets[i];
        }

        /// <summary>Shape from 66 offset floats, joint after joint; the pelvis offset is forced to zero.</summary>
        public static BodyShape FromOffsets(ReadOnlySpan<float> src66)
        {
            var s = new BodyShape();
            for (int i = 3; i < Skeleton.JointCount * 3; i++) s._offsets[i] = src66[i];
            return s;
        }

        /// <summary>Shape from 22 offsets; the pelvis offset is forced to zero.</summary>
        public static BodyShape FromOffsets(ReadOnlySpan<Vec3> offsets22)
        {
            var s = new BodyShape();
            for (int j = 1; j < Skeleton.JointCount; j++) s[j] = offsets22[j];
            return s;
        }

        /// <summary>
        /// Shape from bone lengths (index j = L_j; index 0 ignored): main children are placed at
        /// <c>L_j * restDirection(parent)</c>; the four joints that are not main children (hips from the pelvis,
        /// collars from spine3) take the given offsets, which set both direction and length.
        /// </summary>
        public static BodyShape FromBoneLengths(ReadOnlySpan<float> lengths22, Vec3 leftHip, Vec3 rightHip,
            Vec3 leftCollar, Vec3 rightCollar)
        {
            var s = new BodyShape();
            for (int j = 1; j < Skeleton.JointCount; j++)
                s[j] = Skeleton.RestDirection(Skeleton.Parent(j)) * lengths22[j];
            s[(int)Joint.LeftHip] = leftHip;
            s[(int)Joint.RightHip] = rightHip;
            s[(int)Joint.LeftCollar] = leftCollar;
            s[(int)Joint.RightCollar] = rightCollar;
            return s;
        }

        /// <summary>Every offset multiplied by <paramref name="factor"/> (heights scale linearly).</summary>
        public readonly BodyShape Scaled(float factor)
        {
            BodyShape s = this;
            for (int i = 0; i < Skeleton.JointCount * 3; i++) s._offsets[i] *= factor;
            return s;
        }

        /// <summary>Copy whose main-child offsets are projected onto their rest direction, keeping the length, as
        /// the contract requires of retargeted shapes.</summary>
        public readonly BodyShape WithMainChildrenAlongRest()
        {
            BodyShape s = this;
            for (int j = 1; j < Skeleton.JointCount; j++)
                if (Skeleton.IsMainChild(j)) s[j] = Skeleton.RestDirection(Skeleton.Parent(j)) * this[j].Length;
            return s;
        }

        /// <summary>
        /// A plausible adult of height 1.70 m (proportions close to SMPL's neutral body): a fallback and a test
        /// fixture, not a measured person. Built on each call so Burst never needs a managed static initialiser.
        /// </summary>
        public static BodyShape Default
        {
            get
            {
                Span<float> l = stackalloc float[Skeleton.JointCount];
                l[(int)Joint.Spine1] = 0.12f;
                l[(int)Joint.LeftKnee] = l[(int)Joint.RightKnee] = 0.42f;
                l[(int)Joint.Spine2] = 0.14f;
                l[(int)Joint.LeftAnkle] = l[(int)Joint.RightAnkle] = 0.43f;
                l[(int)Joint.Spine3] = 0.06f;
                l[(int)Joint.LeftFoot] = l[(int)Joint.RightFoot] = 0.13f;
                l[(int)Joint.Neck] = 0.23f;
                l[(int)Joint.Head] = 0.11f;
                l[(int)Joint.LeftShoulder] = l[(int)Joint.RightShoulder] = 0.12f;
                l[(int)Joint.LeftElbow] = l[(int)Joint.RightElbow] = 0.26f;
                l[(int)Joint.LeftWrist] = l[(int)Joint.RightWrist] = 0.24f;
                // Hips below and slightly behind the pelvis; collars above spine3, a little behind.
                return FromBoneLengths(l, new Vec3(-0.09f, -0.09f, -0.01f), new Vec3(0.09f, -0.09f, -0.01f),
                    new Vec3(-0.075f, 0.11f, -0.02f), new Vec3(0.075f, 0.11f, -0.02f));
            }
        }
    }
}
