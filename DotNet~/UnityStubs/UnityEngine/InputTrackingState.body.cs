// UnityEngine.XR.InputTrackingState (the XR module), with its values from Unity's Script Reference.
using System;

namespace UnityEngine.XR
{
    [Flags]
    public enum InputTrackingState : uint
    {
        None = 0,
        Position = 1 << 0,
        Rotation = 1 << 1,
        Velocity = 1 << 2,
        AngularVelocity = 1 << 3,
        Acceleration = 1 << 4,
        AngularAcceleration = 1 << 5,
        All = (1 << 6) - 1,
    }
}
