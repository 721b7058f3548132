namespace EgoMDM.Core
{
    /// <summary>One recorded device report: which device (signals.md order) and what it reported.</summary>
    public struct DeviceSample
    {
        public int device;
        public DevicePose pose;

        public DeviceSample(int device, DevicePose pose)
        {
            this.device = device;
            this.pose = pose;
        }
    }
}
