using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The user's <see cref="BodyShape"/> from a height: the body model's default body scaled so that its height
    /// (body-model.md: head joint above the toe joints plus the 0.10 m margin) is the given one, and the height
    /// that puts the body model's eyes where a standing user's HMD is. The eye-to-height relation is the body
    /// model's own, not anthropometry's: the trainer places the HMD at <see cref="EyeOffset"/> in the head joint's
    /// frame, scaled by height / <see cref="NominalHeight"/> (<c>Training~/egomdm_train/devices.py</c>), so a
    /// standing body of height H has its HMD at <c>(H - 0.10) + (R * EyeOffset).y * H / 1.70</c> above the floor,
    /// higher on the head than a person's eyes are. The HMD route therefore gives the body whose
    /// devices match the user's, which is what the model was trained on; an entered stature gives a body a few
    /// centimetres taller than that (signals.md, "Height calibration").
    /// </summary>
    public static class HeightCalibration
    {
        /// <summary>Shortest and tallest height accepted (m): the range the model saw (1.05 to 1.95 m) with a margin.</summary>
        public const float MinHeight = 1.0f, MaxHeight = 2.3f;
        /// <summary>Height at which <see cref="EyeOffset"/> applies unscaled (devices.py NOMINAL_HEIGHT).</summary>
        public const float NominalHeight = 1.70f;
        /// <summary>The HMD in the head joint's frame at <see cref="NominalHeight"/> (devices.py EYE_OFFSET): up and forward.</summary>
        public static Vec3 EyeOffset => new Vec3(0f, 0.08f, 0.09f);

        /// <summary>The default body scaled to <paramref name="height"/>; false (with the reason) outside
        /// <see cref="MinHeight"/>..<see cref="MaxHeight"/> or for a non-finite height.</summary>
        public static bool TryFromHeight(float height, out BodyShape shape, out string error)
        {
            shape = BodyShape.Default;
            if (!CheckHeight(height, "the entered height", out error)) return false;
            shape = Scaled(height);
            return true;
        }

        /// <summary>The default body scaled so that its height is <paramref name="height"/> (the margin is not scaled).</summary>
        public static BodyShape Scaled(float height)
        {
            BodyShape d = BodyShape.Default;
            float span = d.Height - BodyShape.HeightMargin;
            return d.Scaled((height - BodyShape.HeightMargin) / span);
        }

        /// <summary>Where the body model of <paramref name="height"/>, standing on the floor, has its HMD (m above the
        /// floor) when its head is turned by <paramref name="headRotation"/> (the HMD's rotation).</summary>
        public static float EyeHeight(float height, Quat headRotation)
        {
            float k = (Quat.NormalizeSafe(headRotation) * EyeOffset).y;
            return height - BodyShape.HeightMargin + k * height / NominalHeight;
        }

        /// <summary>
        /// The height whose standing body model has its HMD at <paramref name="eyeHeight"/> above the floor with
        /// the HMD turned by <paramref name="hmdRotation"/>: the inverse of <see cref="EyeHeight"/>,
        /// <c>H = (E + 0.10) / (1 + k / 1.70)</c> with <c>k = (R * EyeOffset).y</c>.
        /// </summary>
        public static float HeightFromEye(float eyeHeight, Quat hmdRotation)
        {
            float k = (Quat.NormalizeSafe(hmdRotation) * EyeOffset).y;
            return (eyeHeight + BodyShape.HeightMargin) / (1f + k / NominalHeight);
        }

        internal static bool CheckHeight(float height, string what, out string error)
        {
            if (!float.IsFinite(height))
            {
                error = $"{what} is not a number.";
                return false;
            }
            if (height < MinHeight || height > MaxHeight)
            {
                error = $"{what} is {height:0.00} m; the body model covers {MinHeight:0.0} to {MaxHeight:0.0} m"
                    + (height < MinHeight ? " (is the tracking origin on the floor, and the user standing?)." : " (is the tracking origin on the floor?).");
                return false;
            }
            error = null;
            return true;
        }
    }
}
