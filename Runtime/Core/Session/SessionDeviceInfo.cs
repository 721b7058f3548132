namespace EgoMDM.Core
{
    /// <summary>What the recording knew about one device: its runtime name and nominal sample rate (0 = unknown).</summary>
    public struct SessionDeviceInfo
    {
        public string name;
        public float nominalRate;

        public SessionDeviceInfo(string name, float nominalRate)
        {
            this.name = name;
            this.nominalRate = nominalRate;
        }
    }
}
