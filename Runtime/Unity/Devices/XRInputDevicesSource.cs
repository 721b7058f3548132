using System;
using EgoMDM.Core;
using UnityEngine;
using UnityEngine.XR;

namespace EgoMDM
{
    /// <summary>
    /// Reads the headset and both controllers from <see cref="InputDevices"/> once per frame into the core's
    /// <see cref="DevicePose"/>s, in the device order of signals.md (head, left, right). OpenXR reports poses in the
    /// tracking space of the XR Origin; with <see cref="trackingSpace"/> set they are moved into world space, the
    /// space the avatar lives in.
    /// Position validity is OpenXR's <c>isTracked</c>, the model's mask (signals.md): a controller out of the
    /// headset's view keeps its IMU rotation but loses position.
    /// A missing or non-finite value never reaches the model: the device is marked untracked and keeps its last
    /// position and rotation (identity before the first sample, as signals.md asks).
    /// </summary>
    [AddComponentMenu("EgoMDM/XR Device Source")]
    [DisallowMultipleComponent]
    public sealed class XRDeviceSource : MonoBehaviour
    {
        [Tooltip("The XR Origin's tracking space; leave empty when it coincides with world space.")]
        public Transform trackingSpace;

        readonly DevicePose[] _poses =
        {
            DevicePose.Missing(0.0), DevicePose.Missing(0.0), DevicePose.Missing(0.0),
        };

        /// <summary>The latest poses, indexed by <see cref="Device"/>.</summary>
        public ReadOnlySpan<DevicePose> Poses => _poses;

        public DevicePose this[Device device] => _poses[(int)device];

        /// <summary>Raised after every poll with the three fresh poses, for a tracker that takes samples.</summary>
        public event Action<XRDeviceSource> Polled;

        void Update()
        {
            Poll(Time.unscaledTimeAsDouble);
        }

        /// <summary>Reads all three devices now and stamps them with <paramref name="timestamp"/> (seconds).</summary>
        public void Poll(double timestamp)
        {
            ReadNode(XRNode.Head, timestamp, ref _poses[(int)Device.Head]);
            ReadNode(XRNode.LeftHand, timestamp, ref _poses[(int)Device.LeftController]);
            ReadNode(XRNode.RightHand, timestamp, ref _poses[(int)Device.RightController]);
            Polled?.Invoke(this);
        }

        void ReadNode(XRNode node, double timestamp, ref DevicePose pose)
        {
            InputDevice device = InputDevices.GetDeviceAtXRNode(node);
            if (!Read(device, timestamp, ref pose)) return;
            if (trackingSpace != null)
            {
                pose.position = trackingSpace.TransformPoint(pose.position.ToVector3()).ToVec3();
                pose.rotation = Quat.NormalizeSafe(trackingSpace.rotation.ToQuat() * pose.rotation);
            }
        }

        /// <summary>
        /// Updates <paramref name="pose"/> from one device; returns false (and leaves the pose untracked at its last
        /// values) when the device is absent. Allocation-free.
        /// </summary>
        public static bool Read(InputDevice device, double timestamp, ref DevicePose pose)
        {
            pose.timestamp = timestamp;
            if (!device.isValid)
            {
                pose.isTracked = false;
                return false;
            }

            if (device.TryGetFeatureValue(CommonUsages.deviceRotation, out Quaternion rotation))
            {
                Quat q = rotation.ToQuat();
                if (IsFinite(q) && Quat.Dot(q, q) > 1e-12f) pose.rotation = Quat.NormalizeSafe(q);
            }

            bool tracked = device.TryGetFeatureValue(CommonUsages.isTracked, out bool isTracked) && isTracked;
            if (tracked && device.TryGetFeatureValue(CommonUsages.devicePosition, out Vector3 position))
            {
                Vec3 p = position.ToVec3();
                tracked = p.IsFinite;
                if (tracked) pose.position = p;
            }
            else
            {
                tracked = false;
            }
            pose.isTracked = tracked;
            return true;
        }

        static bool IsFinite(Quat q) =>
            float.IsFinite(q.x) && float.IsFinite(q.y) && float.IsFinite(q.z) && float.IsFinite(q.w);
    }
}
