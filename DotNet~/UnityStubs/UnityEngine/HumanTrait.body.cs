using System;

namespace UnityEngine
{
    public partial class HumanTrait
    {
        public static string[] BoneName => throw new NotSupportedException();
        public static bool RequiredBone(int i) => throw new NotSupportedException();
    }
}
