// Kinds as in the API database: human and skeleton are fields, the tuning values properties.
using System;

namespace UnityEngine
{
    public partial struct HumanDescription
    {
        public HumanBone[] human;
        public SkeletonBone[] skeleton;

        public float upperArmTwist { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float lowerArmTwist { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float upperLegTwist { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float lowerLegTwist { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float armStretch { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float legStretch { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public float feetSpacing { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public bool hasTranslationDoF { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
