using System;

namespace UnityEngine
{
    public partial class AvatarBuilder
    {
        public static Avatar BuildHumanAvatar(GameObject go, HumanDescription humanDescription) => throw new NotSupportedException();
    }
}
