// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/State/InputState.cs.
using System;

namespace UnityEngine.InputSystem.LowLevel
{
    public static partial class InputState
    {
        public static double currentTime => throw new NotSupportedException();
    }
}
