namespace EgoMDM.Core
{
    /// <summary>What a remote-player message carries (network-format.md): the low nibble of its first byte.</summary>
    public enum PlayerMessageKind : byte
    {
        /// <summary>One frame of the player's three devices (<see cref="PlayerFrame"/>).</summary>
        Frame = 1,
        /// <summary>The player's body (<see cref="BodyShape"/> rest offsets), repeated for late joiners.</summary>
        Body = 2,
    }
}
