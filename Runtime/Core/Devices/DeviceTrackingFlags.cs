using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Which parts of a device's pose its runtime vouches for this frame (OpenXR's tracking state: Unity's
    /// <c>InputTrackingState</c> / <c>trackingState</c> control). A position is valid only with
    /// <see cref="Position"/>, a rotation only with <see cref="Rotation"/>.
    /// </summary>
    [Flags]
    public enum DeviceTrackingFlags
    {
        None = 0,
        Position = 1,
        Rotation = 2,
        PositionAndRotation = Position | Rotation,
    }
}
