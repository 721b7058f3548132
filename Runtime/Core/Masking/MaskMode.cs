namespace EgoMDM.Core
{
    /// <summary>Which of the three synthetic masking cases (signals.md, "Synthetic masking") a window drew.</summary>
    internal enum MaskMode : byte
    {
        /// <summary>Both controller positions masked on every frame (10 %).</summary>
        Both = 0,
        /// <summary>Nothing masked (60 %).</summary>
        None = 1,
        /// <summary>One consecutive masked segment per controller (30 %).</summary>
        Segments = 2,
    }
}
