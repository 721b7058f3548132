namespace EgoMDM.Core
{
    /// <summary>How an avatar whose size differs from the user's takes the user's pose (<see cref="HumanoidRetarget"/>).</summary>
    public enum RetargetMode
    {
        /// <summary>The avatar root is scaled to the user's height; the joints follow, so hands meet the controllers.</summary>
        ScaleAvatarToUser = 0,
        /// <summary>The avatar keeps its size: bone rotations only, the hips' height scaled by the leg-length ratio so
        /// the feet stay on the floor (hands then miss the controllers by the difference in arm length).</summary>
        KeepAvatarProportions = 1,
    }
}
