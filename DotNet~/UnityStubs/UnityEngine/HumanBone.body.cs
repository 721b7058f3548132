using System;

namespace UnityEngine
{
    public partial struct HumanBone
    {
        public HumanLimit limit;

        public string boneName { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public string humanName { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
