namespace EgoMDM.Cli
{
    /// <summary>
    /// Evaluation masking of the controllers' positions, per ground-truth frame: none, the seeded synthetic
    /// generator of signals.md (windows of 120 frames from one Pcg32), or one or both controllers lost throughout.
    /// </summary>
    public enum MaskingMode { None, Seed, Left, Right, Both }
}
