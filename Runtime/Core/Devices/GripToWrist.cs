using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// From the pose a controller reports (OpenXR's grip pose, in Unity's axes) to the pose the model calls a
    /// controller: the wrist's axes (body-model.md, the wrist's frame) placed at the model's grip point (the
    /// trainer's <c>devices.py</c>: 8 cm along the hand and 3 cm towards the palm from the wrist joint, at 1.70 m).
    /// The fields hold that frame in the grip's frame, per hand; the right hand mirrors the left in x.
    /// Documentation~/controllers.md gives the derivation and the uncertainty of every number. Blittable; Apply is
    /// allocation-free and never throws.
    /// </summary>
    [Serializable]
    public struct GripToWrist
    {
        /// <summary>Left: the model's controller point in the grip's frame (m).</summary>
        public Vec3 leftPosition;
        /// <summary>Left: the wrist's axes in the grip's frame.</summary>
        public Quat leftRotation;
        public Vec3 rightPosition;
        public Quat rightRotation;

        /// <summary>
        /// OpenXR defines the grip pose by the hand, not the controller (origin at the closed fist's palm centroid,
        /// -Z through the fingers' tube from little finger to thumb, +X the palm's normal), so every profile has the
        /// same nominal offset: the wrist turned 90 degrees about the grip's Z (left +90, right -90), no
        /// translation. The profile is kept so that a measured per-device correction has a place to go.
        /// </summary>
        public static GripToWrist For(ControllerProfile profile)
        {
            switch (profile)
            {
                case ControllerProfile.MetaQuestTouch:
                case ControllerProfile.ValveIndex:
                case ControllerProfile.PicoController:
                case ControllerProfile.Generic:
                default:
                    return Mirrored(Vec3.Zero, OpenXrLeftWristInGrip);
            }
        }

        /// <summary>Passes every pose through unchanged (sessions recorded in the model's convention).</summary>
        public static GripToWrist Identity => new GripToWrist
        {
            leftPosition = Vec3.Zero, leftRotation = Quat.Identity, rightPosition = Vec3.Zero, rightRotation = Quat.Identity,
        };

        /// <summary>
        /// Left wrist axes in the OpenXR grip frame (Unity axes: the grip's +X the palm normal's direction, +Z
        /// from little finger to thumb, +Y back along the hand to the wrist): the wrist's +X (away from the fingers)
        /// is the grip's +Y, its +Y (the back of the hand) the grip's -X, its +Z (the thumb) the grip's +Z.
        /// </summary>
        public static Quat OpenXrLeftWristInGrip => new Quat(0f, 0f, 0.70710678f, 0.70710678f);

        /// <summary>Offsets given for the left hand, the right one mirrored in x.</summary>
        public static GripToWrist Mirrored(Vec3 leftPosition, Quat leftRotation)
        {
            Quat l = Quat.NormalizeSafe(leftRotation);
            return new GripToWrist
            {
                leftPosition = leftPosition,
                leftRotation = l,
                rightPosition = MirrorX(leftPosition),
                rightRotation = MirrorX(l),
            };
        }

        /// <summary>A point mirrored in x (the left-right mirror of body-model.md).</summary>
        public static Vec3 MirrorX(Vec3 v) => new Vec3(-v.x, v.y, v.z);

        /// <summary>A rotation mirrored in x: <c>M R M</c> with <c>M = diag(-1, 1, 1)</c>.</summary>
        public static Quat MirrorX(Quat q) => new Quat(q.x, -q.y, -q.z, q.w);

        /// <summary>
        /// The model's controller pose from a reported grip pose: <c>p + R * offset</c>, <c>R * rotation</c>; the
        /// head passes through unchanged, and so do <c>isTracked</c> and the timestamp.
        /// </summary>
        public readonly DevicePose Apply(Device device, in DevicePose grip)
        {
            if (device == Device.Head) return grip;
            bool left = device == Device.LeftController;
            Vec3 p = left ? leftPosition : rightPosition;
            Quat q = left ? leftRotation : rightRotation;
            return new DevicePose(grip.position + grip.rotation * p, Quat.NormalizeSafe(grip.rotation * q), grip.isTracked, grip.timestamp);
        }

        /// <summary>The grip pose that <see cref="Apply"/> maps to <paramref name="controller"/>.</summary>
        public readonly DevicePose Inverse(Device device, in DevicePose controller)
        {
            if (device == Device.Head) return controller;
            bool left = device == Device.LeftController;
            Vec3 p = left ? leftPosition : rightPosition;
            Quat q = left ? leftRotation : rightRotation;
            Quat r = Quat.NormalizeSafe(controller.rotation * Quat.Inverse(Quat.NormalizeSafe(q)));
            return new DevicePose(controller.position - r * p, r, controller.isTracked, controller.timestamp);
        }

        /// <summary>The offset that undoes a grip displaced by <paramref name="offset"/> and turned by <paramref name="turn"/>
        /// in its own frame (left; the right hand mirrored): what a runtime reporting <c>p + R offset, R turn</c> needs.</summary>
        public static GripToWrist Undoing(Vec3 offset, Quat turn)
        {
            Quat inv = Quat.Inverse(Quat.NormalizeSafe(turn));
            return Mirrored(-(inv * offset), inv);
        }
    }
}
