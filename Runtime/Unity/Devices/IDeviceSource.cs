using System;
using EgoMDM.Core;

namespace EgoMDM
{
    /// <summary>
    /// Where the avatar's three devices come from: the Input System's OpenXR controls, the legacy
    /// <c>UnityEngine.XR.InputDevices</c>, a replayed session or a remote player's stream. A source only reports
    /// what the devices said; the core's gathering rules decide what is valid. Poses are in the tracking space (the
    /// XR Origin's camera floor offset) on the Input System's clock (<c>Time.realtimeSinceStartupAsDouble</c>'s
    /// timeline), and a controller's is its grip pose as OpenXR reports it: <see cref="EgoMDMBody"/> applies
    /// <see cref="GripToWrist"/> once. A source replaying the model's controller frames (a recorded session) reports
    /// <see cref="GripToWrist.Inverse"/> of them.
    /// </summary>
    public interface IDeviceSource
    {
        /// <summary>
        /// Fills <paramref name="readings"/> (length 3, in <see cref="Device"/> order: head, left, right) with this
        /// frame's readings. Allocation-free; never throws for missing devices (they read as disconnected).
        /// </summary>
        void Read(Span<DeviceReading> readings);
    }
}
