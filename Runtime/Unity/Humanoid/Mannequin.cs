using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// The default body: a humanoid built at runtime from the body model's rest pose, since no humanoid model can be
    /// shipped with the package. One bone per joint (named by its <see cref="HumanBodyBones"/>, parented as in
    /// <see cref="Skeleton.Parent"/>, at the rest offsets of the shape), a primitive mesh per bone, and a Mecanim
    /// humanoid <see cref="Avatar"/> whose skeleton is that rest pose (the body model's T-pose, facing +Z), so any
    /// humanoid animation and <see cref="HumanoidDriver"/> drive it like an imported model.
    /// </summary>
    public static class Mannequin
    {
        /// <summary>Limb thickness as a share of the body's height.</summary>
        const float Thickness = 0.045f;

        /// <summary>
        /// Builds the mannequin under <paramref name="parent"/> (world root when null), standing on its root's floor.
        /// Throws <see cref="ArgumentException"/> for an invalid shape (<see cref="BodyShape.IsValid"/>) and
        /// <see cref="InvalidOperationException"/> when Mecanim refuses the avatar (its message is logged by Unity).
        /// </summary>
        public static Animator Build(Transform parent, in BodyShape shape)
        {
            if (!shape.IsValid)
                throw new ArgumentException("Mannequin.Build: the body shape is not valid (non-finite or zero-length bones).", nameof(shape));

            var root = new GameObject("EgoMDM Mannequin");
            root.transform.SetParent(parent, false);

            var bones = new Transform[Skeleton.JointCount];
            var skeleton = new SkeletonBone[Skeleton.JointCount + 1];
            var human = new HumanBone[Skeleton.JointCount];
            skeleton[0] = Bone(root.name, Vector3.zero);
            float lowest = 0f;
            for (int j = 0; j < Skeleton.JointCount; j++) lowest = Mathf.Min(lowest, shape.RestPosition(j).y);

            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                HumanBodyBones humanBone = HumanoidBones.Of(j);
                var bone = new GameObject(HumanoidMap.BoneName(j));
                int parentJoint = Skeleton.Parent(j);
                bone.transform.SetParent(parentJoint < 0 ? root.transform : bones[parentJoint], false);
                // The pelvis stands high enough for the lowest joint (a toe) to touch the floor.
                Vector3 local = parentJoint < 0 ? new Vector3(0f, -lowest, 0f) : shape.Offset(j).ToVector3();
                bone.transform.localPosition = local;
                bones[j] = bone.transform;
                skeleton[j + 1] = Bone(bone.name, local);
                human[j] = new HumanBone
                {
                    boneName = bone.name,
                    humanName = HumanTrait.BoneName[(int)humanBone],
                    limit = new HumanLimit { useDefaultValues = true },
                };
            }

            float height = shape.Height;
            for (int j = 0; j < Skeleton.JointCount; j++) AddVisual(bones[j], j, shape, height);

            var description = new HumanDescription
            {
                human = human,
                skeleton = skeleton,
                upperArmTwist = 0.5f,
                lowerArmTwist = 0.5f,
                upperLegTwist = 0.5f,
                lowerLegTwist = 0.5f,
                armStretch = 0.05f,
                legStretch = 0.05f,
                feetSpacing = 0f,
                hasTranslationDoF = false,
            };
            Avatar avatar = AvatarBuilder.BuildHumanAvatar(root, description);
            if (avatar == null || !avatar.isValid || !avatar.isHuman)
            {
                UnityEngine.Object.DestroyImmediate(root);
                throw new InvalidOperationException("Mannequin.Build: Mecanim refused the mannequin's humanoid avatar.");
            }
            avatar.name = "EgoMDM Mannequin Avatar";

            Animator animator = root.AddComponent<Animator>();
            animator.avatar = avatar;
            return animator;
        }

        static SkeletonBone Bone(string name, Vector3 position) => new SkeletonBone
        {
            name = name,
            position = position,
            rotation = Quaternion.identity,
            scale = Vector3.one,
        };

        // A capsule from each joint to its main child; a sphere for the head, boxes for hands and toes. The visuals
        // are children of the bones, not bones themselves, so they stay out of the avatar's skeleton.
        static void AddVisual(Transform bone, int joint, in BodyShape shape, float height)
        {
            float thick = Thickness * height;
            int child = Skeleton.MainChild(joint);
            GameObject visual;
            if (child >= 0)
            {
                Vector3 d = shape.Offset(child).ToVector3();
                float length = d.magnitude;
                visual = Primitive(PrimitiveType.Capsule, bone);
                visual.transform.localPosition = d * 0.5f;
                visual.transform.localRotation = Quaternion.FromToRotation(Vector3.up, d);
                float width = joint == (int)Joint.Pelvis || joint == (int)Joint.Spine1 || joint == (int)Joint.Spine2 ||
                              joint == (int)Joint.Spine3 ? 2.5f * thick : thick;
                visual.transform.localScale = new Vector3(width, 0.5f * (length + width), width);
            }
            else if (joint == (int)Joint.Head)
            {
                visual = Primitive(PrimitiveType.Sphere, bone);
                visual.transform.localPosition = new Vector3(0f, 1.2f * thick, 0.3f * thick);
                visual.transform.localScale = Vector3.one * (4.5f * thick);
            }
            else
            {
                visual = Primitive(PrimitiveType.Cube, bone);
                bool hand = joint == (int)Joint.LeftWrist || joint == (int)Joint.RightWrist;
                Vector3 along = hand ? shape.Offset(joint).ToVector3().normalized : Vector3.forward;
                visual.transform.localPosition = along * (1.5f * thick);
                visual.transform.localScale = hand ? new Vector3(3f * thick, thick, 2f * thick) : new Vector3(1.8f * thick, thick, 2f * thick);
            }
            visual.name = bone.name + " (visual)";
        }

        static GameObject Primitive(PrimitiveType type, Transform parent)
        {
            GameObject go = GameObject.CreatePrimitive(type);
            // Colliders would push physics objects around and are not wanted on a body that follows the devices.
            Collider collider = go.GetComponent<Collider>();
            if (collider != null) UnityEngine.Object.DestroyImmediate(collider);
            go.transform.SetParent(parent, false);
            return go;
        }
    }
}
