namespace EgoMDM.Core
{
    /// <summary>
    /// Whether a headset is on the user's head, from its proximity sensor (OpenXR's <c>userPresence</c>). A runtime
    /// without presence sensing may leave that control at "absent" for good, which would freeze the body for ever;
    /// so the sensor is believed only once it has said "present" at least once for this headset, and until then the
    /// headset counts as worn. Call <see cref="Reset"/> when the headset changes. Blittable, allocation-free.
    /// </summary>
    public struct XRPresenceSensor
    {
        bool _seenPresent;

        /// <summary>True once this headset's sensor has reported the user present.</summary>
        public readonly bool isTrusted => _seenPresent;

        /// <param name="hasSensor">Whether the headset exposes a presence control at all.</param>
        /// <param name="present">The control's value this frame.</param>
        public bool IsOnHead(bool hasSensor, bool present)
        {
            if (!hasSensor) return true;
            if (present) _seenPresent = true;
            return present || !_seenPresent;
        }

        public void Reset() => _seenPresent = false;
    }
}
