namespace EgoMDM.Core
{
    /// <summary>How an animation system interpolates rotation keys, which a key reduction must match.</summary>
    public enum RotationInterpolation
    {
        /// <summary>Spherical linear interpolation along the shorter arc.</summary>
        Slerp,
        /// <summary>Component-wise linear interpolation then normalisation (quaternion curves with linear tangents).</summary>
        Nlerp,
    }
}
