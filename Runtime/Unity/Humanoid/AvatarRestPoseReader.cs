using System.Collections.Generic;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// Reads a humanoid's rest pose, in the axes of its Animator's transform, into an <see cref="AvatarRestPose"/>.
    /// Positions are in metres as the avatar stands in the scene (the root's world scale applied), the units
    /// <see cref="HumanoidRetarget"/> measures heights in: so an imported model whose root is scaled gets its real
    /// height, and the driver's factor multiplies the root's scale of that moment (<see cref="AvatarPlacement"/>).
    /// <para>
    /// The rest pose is the avatar's <see cref="HumanDescription.skeleton"/>: the pose Mecanim was configured with
    /// (the T-pose its importer enforces), which is what the body model's T-pose maps onto. The bones' current
    /// transforms are not used because they hold whatever the Animator last wrote, and a rebind to get back to the
    /// scene's bind pose would reset every animation layer of a running Animator. A transform the skeleton does not
    /// name (a hierarchy changed after import) falls back to its current local pose.
    /// </para>
    /// </summary>
    public static class AvatarRestPoseReader
    {
        public static AvatarRestPose Read(Animator animator, Transform[] bones)
        {
            var rest = new AvatarRestPose();
            var skeleton = new Dictionary<string, SkeletonBone>();
            Avatar avatar = animator.avatar;
            if (avatar != null)
            {
                SkeletonBone[] bonesOfSkeleton = avatar.humanDescription.skeleton;
                if (bonesOfSkeleton != null)
                    foreach (SkeletonBone b in bonesOfSkeleton)
                        if (b.name != null && !skeleton.ContainsKey(b.name)) skeleton.Add(b.name, b);
            }

            Transform root = animator.transform;
            Vector3 rootScale = root.lossyScale;
            for (int j = 0; j < bones.Length; j++)
            {
                if (bones[j] == null)
                {
                    rest.SetMissing(j);
                    continue;
                }
                RootSpacePose(bones[j], root, skeleton, out Vector3 position, out Quaternion rotation);
                rest.SetBone(j, Vector3.Scale(rootScale, position).ToVec3(), rotation.ToQuat());
            }
            return rest;
        }

        // Composes the rest local poses from the bone up to (not including) the root.
        static void RootSpacePose(Transform bone, Transform root, Dictionary<string, SkeletonBone> skeleton,
            out Vector3 position, out Quaternion rotation)
        {
            position = Vector3.zero;
            rotation = Quaternion.identity;
            for (Transform t = bone; t != null && t != root; t = t.parent)
            {
                Vector3 p;
                Quaternion r;
                Vector3 s;
                if (skeleton.TryGetValue(t.name, out SkeletonBone b))
                {
                    p = b.position; r = b.rotation; s = b.scale;
                }
                else
                {
                    p = t.localPosition; r = t.localRotation; s = t.localScale;
                }
                position = p + r * Vector3.Scale(s, position);
                rotation = r * rotation;
            }
        }
    }
}
