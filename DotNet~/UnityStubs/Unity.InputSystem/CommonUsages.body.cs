// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Controls/CommonUsages.cs.
using UnityEngine.InputSystem.Utilities;

namespace UnityEngine.InputSystem
{
    public static partial class CommonUsages
    {
        public static readonly InternedString LeftHand;
        public static readonly InternedString RightHand;
    }
}
