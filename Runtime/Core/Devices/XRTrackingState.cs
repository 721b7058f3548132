namespace EgoMDM.Core
{
    /// <summary>
    /// OpenXR's tracking state as Unity reports it (the bits of <c>UnityEngine.XR.InputTrackingState</c>, read from the
    /// Input System's <c>trackingState</c> integer control or <c>CommonUsages.trackingState</c>) mapped onto the core's
    /// <see cref="DeviceTrackingFlags"/>. Only the pose bits matter to the model; velocity and acceleration bits are
    /// dropped, and unknown bits are ignored rather than misread.
    /// </summary>
    public static class XRTrackingState
    {
        /// <summary><c>InputTrackingState.Position</c>.</summary>
        public const int PositionBit = 1 << 0;
        /// <summary><c>InputTrackingState.Rotation</c>.</summary>
        public const int RotationBit = 1 << 1;

        public static DeviceTrackingFlags ToFlags(int inputTrackingState)
        {
            DeviceTrackingFlags flags = DeviceTrackingFlags.None;
            if ((inputTrackingState & PositionBit) != 0) flags |= DeviceTrackingFlags.Position;
            if ((inputTrackingState & RotationBit) != 0) flags |= DeviceTrackingFlags.Rotation;
            return flags;
        }
    }
}
