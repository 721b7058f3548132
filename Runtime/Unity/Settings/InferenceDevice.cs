namespace EgoMDM
{
    /// <summary>Where the networks run. The CPU (Burst) backend is the default: the graphs are small, and it
    /// reads the outputs back without allocating; the GPU backend reads each output back with a blocking copy.</summary>
    public enum InferenceDevice
    {
        Cpu = 0,
        Gpu = 1,
    }
}
