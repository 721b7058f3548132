using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The heading frame of the HMD at one tick (signals.md, "Canonical frame"): origin under the HMD on the floor
    /// plane, rotated by the HMD's yaw about +Y. Expressing every signal in it makes the model blind to where the
    /// user stands and which way they face.
    /// </summary>
    [Serializable]
    public struct CanonicalFrame
    {
        /// <summary>O_t = (hmd.x, 0, hmd.z).</summary>
        public Vec3 origin;
        /// <summary>Heading angle (rad); Y_t * (0,0,1) = (sin yaw, 0, cos yaw).</summary>
        public float yaw;
        /// <summary>Y_t, the rotation by <see cref="yaw"/> about +Y.</summary>
        public Quat rotation;

        public static readonly CanonicalFrame Identity = new CanonicalFrame(Vec3.Zero, 0f);

        public CanonicalFrame(Vec3 origin, float yaw)
        {
            this.origin = new Vec3(origin.x, 0f, origin.z);
            this.yaw = yaw;
            rotation = Quat.YawRotation(yaw);
        }

        /// <summary>
        /// Frame of an HMD pose. The heading blends the forward axis with the up axis (h = f - f.y * u, flattened)
        /// so that it stays defined when the user looks straight up or down. Yaw 0 when the heading vanishes or
        /// the input is not finite (documented fallback).
        /// </summary>
        public static CanonicalFrame FromHmd(Vec3 position, Quat rotation)
        {
            Quat r = Quat.NormalizeSafe(rotation);
            Vec3 f = r * Vec3.UnitZ;
            Vec3 u = r * Vec3.UnitY;
            double hx = (double)f.x - (double)f.y * u.x;
            double hz = (double)f.z - (double)f.y * u.z;
            float yaw = hx * hx + hz * hz < 1e-18 ? 0f : (float)System.Math.Atan2(hx, hz);
            Vec3 origin = position.IsFinite ? position : Vec3.Zero;
            return new CanonicalFrame(origin, yaw);
        }

        /// <summary>
        /// The origin and rotation to use for a frame that may be corrupt (a default value, a deserialised one): this
        /// frame's when they are finite and the rotation is not zero, else rebuilt from <see cref="yaw"/> (origin 0 if
        /// that is not finite either, yaw 0 if it is not finite). Used by the decoder and the foot plant.
        /// </summary>
        public readonly void GetSanitized(out Vec3 sanitizedOrigin, out Quat sanitizedRotation)
        {
            if (origin.IsFinite && rotation.IsFinite && rotation.LengthSquared > 1e-12f)
            {
                sanitizedOrigin = origin;
                sanitizedRotation = Quat.NormalizeSafe(rotation);
                return;
            }
            sanitizedOrigin = origin.IsFinite ? origin : Vec3.Zero;
            sanitizedRotation = Quat.YawRotation(float.IsFinite(yaw) ? yaw : 0f);
        }

        public Vec3 ToCanonicalPoint(Vec3 worldPoint) => Quat.Inverse(rotation) * (worldPoint - origin);
        public Vec3 ToCanonicalVector(Vec3 worldVector) => Quat.Inverse(rotation) * worldVector;
        public Quat ToCanonical(Quat worldRotation) => Quat.Inverse(rotation) * worldRotation;

        public Vec3 ToWorldPoint(Vec3 canonicalPoint) => rotation * canonicalPoint + origin;
        public Vec3 ToWorldVector(Vec3 canonicalVector) => rotation * canonicalVector;
        public Quat ToWorld(Quat canonicalRotation) => rotation * canonicalRotation;
    }
}
