namespace EgoMDM.Core
{
    /// <summary>Which hand a runtime says a controller is held in (the Input System's <c>LeftHand</c>/<c>RightHand</c> usage).</summary>
    public enum XRHandUsage
    {
        None = 0,
        Left = 1,
        Right = 2,
    }

    /// <summary>What <see cref="XRControllerRoles"/> needs to know of one connected controller this frame. Blittable.</summary>
    public struct XRControllerCandidate
    {
        public XRHandUsage usage;
        /// <summary>The runtime's <c>isTracked</c>.</summary>
        public bool isTracked;
        /// <summary>When its state last changed (the source's clock).</summary>
        public double lastUpdateTime;

        public XRControllerCandidate(XRHandUsage usage, bool isTracked, double lastUpdateTime)
        {
            this.usage = usage;
            this.isTracked = isTracked;
            this.lastUpdateTime = lastUpdateTime;
        }
    }
}
