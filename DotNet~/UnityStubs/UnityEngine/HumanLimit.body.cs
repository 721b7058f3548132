using System;

namespace UnityEngine
{
    public partial struct HumanLimit
    {
        public bool useDefaultValues { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
