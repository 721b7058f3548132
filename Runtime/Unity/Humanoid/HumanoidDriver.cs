using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// Drives a Mecanim humanoid's bones with the body model's poses. The avatar's rest pose is read once
    /// (<see cref="AvatarRestPoseReader"/>); each <see cref="Apply"/> retargets the pose onto it
    /// (<see cref="HumanoidRetarget"/>: the avatar scaled to the user, or its proportions kept) and writes the 22
    /// mapped bones' rotations, the hips' position and the avatar's scale. Nothing else is touched, so the Animator's
    /// other layers (fingers, face, eyes) keep animating.
    /// <para>
    /// Call <see cref="Apply"/> after the Animator has evaluated (from <c>LateUpdate</c>), or the Animator overwrites
    /// the bones. The pose is only decoded in <c>LateUpdate</c>, after the Animator: an animation job in the
    /// Animator's graph (Animation Rigging's way) would run before it exists and show it a frame late. The bones are
    /// written on the main thread, parents first: a bone's world rotation depends on its parent's, and an
    /// <c>IJobParallelForTransform</c> promises no order within one hierarchy; for 22 bones the writes cost less
    /// than scheduling a job.
    /// </para>
    /// </summary>
    public sealed class HumanoidDriver : IDisposable
    {
        readonly Animator _animator;
        readonly Transform _root;
        readonly Transform[] _bones;          // by joint; null where the avatar lacks an optional bone
        readonly int[] _order;                // joints with a bone, parents before children
        readonly Quat[] _rotations = new Quat[Skeleton.JointCount];
        readonly Vector3 _rootScale;
        HumanoidRetarget _retarget;
        bool _disposed;

        HumanoidDriver(Animator animator, Transform[] bones, int[] order, in HumanoidRetarget retarget)
        {
            _animator = animator;
            _root = animator.transform;
            _bones = bones;
            _order = order;
            _retarget = retarget;
            _rootScale = _root.localScale;
        }

        /// <summary>
        /// A driver for <paramref name="animator"/>, or false with <paramref name="error"/> saying why not: no animator,
        /// no humanoid avatar, a required bone not mapped, or a rest pose the retargeting refuses.
        /// </summary>
        public static bool TryCreate(Animator animator, out HumanoidDriver driver, out string error)
        {
            driver = null;
            if (animator == null)
            {
                error = "HumanoidDriver: no Animator was given.";
                return false;
            }
            Avatar avatar = animator.avatar;
            if (avatar == null || !avatar.isValid || !avatar.isHuman || !animator.isHuman)
            {
                error = "HumanoidDriver: the Animator on '" + animator.name + "' has no valid humanoid Avatar " +
                        "(set the model's Rig > Animation Type to Humanoid).";
                return false;
            }

            var bones = new Transform[Skeleton.JointCount];
            string missing = null;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                bones[j] = animator.GetBoneTransform(HumanoidBones.Of(j));
                if (bones[j] == null && !HumanoidBones.IsOptional(j))
                    missing = missing == null ? HumanoidMap.BoneName(j) : missing + ", " + HumanoidMap.BoneName(j);
            }
            if (missing != null)
            {
                error = "HumanoidDriver: the humanoid on '" + animator.name + "' has no bone mapped for " + missing + ".";
                return false;
            }

            AvatarRestPose rest = AvatarRestPoseReader.Read(animator, bones);
            if (!HumanoidRetarget.TryCreate(rest, out HumanoidRetarget retarget, out string retargetError))
            {
                error = "HumanoidDriver: the rest pose of '" + animator.name + "' cannot be retargeted: " + retargetError;
                return false;
            }

            driver = new HumanoidDriver(animator, bones, ParentsFirst(bones), retarget);
            error = null;
            return true;
        }

        /// <summary>The avatar's height in its rest pose (m, before any scaling).</summary>
        public float avatarHeight => _retarget.AvatarHeight;

        /// <summary>Whether the avatar is scaled to the user's body or keeps its own proportions.</summary>
        public RetargetMode mode { get; set; }

        /// <summary>The animator this driver writes.</summary>
        public Animator animator => _animator;

        /// <summary>
        /// Poses the avatar. <paramref name="pose"/> is in the local space of <paramref name="space"/> (world space when
        /// null), with the floor at y = 0; <paramref name="user"/> is the user's body. The retargeting gives the bone
        /// rotations and the hips in the avatar root's space (<see cref="HumanoidRetarget.Apply"/>);
        /// <see cref="AvatarPlacement"/> puts that root on the floor under the hips, turned like
        /// <paramref name="space"/> and scaled by the retargeting's factor times its own scale at creation (a scaled
        /// <paramref name="space"/> is not supported), and says where the hips go; the hips and the mapped bones are
        /// then set in world space. A non-finite hips position leaves the avatar as it was, a non-finite bone
        /// rotation that bone. Allocation-free; does nothing after <see cref="Dispose"/> or once the avatar is destroyed.
        /// </summary>
        public void Apply(in BodyPose pose, in BodyShape user, Transform space)
        {
            if (_disposed || _root == null) return;
            _retarget.Apply(pose, user, mode, _rotations, out Vec3 hips, out float scale);
            // A non-finite result (a broken pose) would make Unity log an error per bone per frame: hold the last one.
            if (!AvatarPlacement.TryPlace(hips, scale, out AvatarPlacement place)) return;

            Quaternion spaceRotation = space != null ? space.rotation : Quaternion.identity;
            Vector3 hipsWorld = ToWorld(space, place.hipsPosition.ToVector3());
            _root.SetPositionAndRotation(ToWorld(space, place.rootPosition.ToVector3()), spaceRotation);
            _root.localScale = _rootScale * place.rootScale;
            for (int i = 0; i < _order.Length; i++)
            {
                int j = _order[i];
                Transform bone = _bones[j];
                if (bone == null || !_rotations[j].IsFinite) continue;
                bone.rotation = spaceRotation * _rotations[j].ToQuaternion();
                if (j == (int)Joint.Pelvis) bone.position = hipsWorld;
            }
        }

        /// <summary>Gives the avatar its scale back and stops driving it.</summary>
        public void Dispose()
        {
            if (_disposed) return;
            _disposed = true;
            if (_root != null) _root.localScale = _rootScale;
        }

        static Vector3 ToWorld(Transform space, Vector3 p) => space != null ? space.TransformPoint(p) : p;

        // Skeleton order is already parents first (every parent index is below its child's), so the order is the
        // joints that have a bone; checked here so a change of the joint order cannot silently break the writes.
        static int[] ParentsFirst(Transform[] bones)
        {
            int count = 0;
            for (int j = 0; j < bones.Length; j++) if (bones[j] != null) count++;
            var order = new int[count];
            int k = 0;
            for (int j = 0; j < bones.Length; j++)
            {
                if (Skeleton.Parent(j) >= j) throw new InvalidOperationException("Skeleton joints are not ordered parents first.");
                if (bones[j] != null) order[k++] = j;
            }
            return order;
        }
    }
}
