namespace EgoMDM.Core
{
    /// <summary>The frames to key per curve of a <see cref="HumanoidClip"/> (<see cref="HumanoidBake.ReduceKeys"/>).</summary>
    public sealed class HumanoidClipKeys
    {
        /// <summary>Kept frames of the hips position curve (x, y, z share keys).</summary>
        public int[] Hips;
        /// <summary>Kept frames of each bone's rotation curve (22, empty for bones the avatar lacks).</summary>
        public int[][] Bones;
        /// <summary>Keys kept over all curves, and the keys before reduction.</summary>
        public long KeptKeys, OriginalKeys;
    }
}
