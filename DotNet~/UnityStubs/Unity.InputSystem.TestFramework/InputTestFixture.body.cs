// Stand-in for com.unity.inputsystem 1.14.0 Tests/TestFixture/InputTestFixture.cs (assembly Unity.InputSystem.TestFramework).
using System;
using UnityEngine.InputSystem.Controls;

namespace UnityEngine.InputSystem
{
    public partial class InputTestFixture
    {
        public virtual void Setup() => throw new NotSupportedException();
        public virtual void TearDown() => throw new NotSupportedException();

        public void Press(ButtonControl button, double time = -1, double timeOffset = 0, bool queueEventOnly = false) => throw new NotSupportedException();
        public void Release(ButtonControl button, double time = -1, double timeOffset = 0, bool queueEventOnly = false) => throw new NotSupportedException();

        public void Set<TValue>(InputControl<TValue> control, TValue state, double time = -1, double timeOffset = 0, bool queueEventOnly = false)
            where TValue : struct => throw new NotSupportedException();

        public double currentTime { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
