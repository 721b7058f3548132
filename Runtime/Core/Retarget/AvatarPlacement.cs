namespace EgoMDM.Core
{
    /// <summary>
    /// Where a retargeted avatar stands in the pose's space (the tracking space): the step between
    /// <see cref="HumanoidRetarget.Apply"/> and the transforms. The retargeting gives bone rotations and the hips
    /// position in the avatar root's space, for a root at the tracking space's origin, turned like it and scaled by
    /// <c>avatarScale</c>; this moves that root onto the floor (y = 0) under the hips instead, so that what follows the
    /// avatar's root (shadows, colliders, a name tag) follows the user, and says where the hips then are. The bone
    /// rotations need nothing: the root is turned like the tracking space, so root-space rotations are tracking-space
    /// rotations. The retargeting's units are those the avatar's rest pose was measured in (its size in the scene
    /// when the driver was made), so <see cref="rootScale"/> multiplies the root's scale of that moment. Blittable,
    /// allocation-free, exception-free.
    /// </summary>
    public struct AvatarPlacement
    {
        /// <summary>The avatar root's position (tracking space, on the floor under the hips).</summary>
        public Vec3 rootPosition;
        /// <summary>The hips bone's position (tracking space).</summary>
        public Vec3 hipsPosition;
        /// <summary>The factor on the root's scale at calibration (1 when the avatar keeps its size).</summary>
        public float rootScale;

        /// <summary>
        /// The placement for <see cref="HumanoidRetarget.Apply"/>'s <paramref name="rootSpaceHips"/> and
        /// <paramref name="avatarScale"/> (a scale that is not positive and finite counts as 1). False, with nothing
        /// placed, for non-finite hips: the avatar is to stay as it was.
        /// </summary>
        public static bool TryPlace(Vec3 rootSpaceHips, float avatarScale, out AvatarPlacement placement)
        {
            placement = default;
            if (!rootSpaceHips.IsFinite) return false;
            float s = avatarScale > 0f && !float.IsInfinity(avatarScale) ? avatarScale : 1f;
            Vec3 hips = rootSpaceHips * s;
            if (!hips.IsFinite) return false;
            placement.hipsPosition = hips;
            placement.rootPosition = new Vec3(hips.x, 0f, hips.z);
            placement.rootScale = s;
            return true;
        }
    }
}
