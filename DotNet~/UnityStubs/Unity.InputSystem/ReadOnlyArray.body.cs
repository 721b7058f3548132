// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Utilities/ReadOnlyArray.cs.
using System;

namespace UnityEngine.InputSystem.Utilities
{
    public partial struct ReadOnlyArray<TValue>
    {
        public int Count => throw new NotSupportedException();
        public TValue this[int index] => throw new NotSupportedException();
    }
}
