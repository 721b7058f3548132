using System;

namespace UnityEngine
{
    public partial class Avatar : Object
    {
        public bool isValid => throw new NotSupportedException();
        public bool isHuman => throw new NotSupportedException();
        public HumanDescription humanDescription => throw new NotSupportedException();
    }
}
