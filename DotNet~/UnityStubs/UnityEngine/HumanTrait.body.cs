using System;

namespace UnityEngine
{
    public partial class HumanTrait
    {
        public static string[] BoneName => throw new NotSupportedException();
    }
}
