namespace EgoMDM.Core
{
    /// <summary>
    /// Where the HMD puts the avatar's head joint (model.md, decoding step 2b). The headset reports the pose of the
    /// eyes' midpoint; the head joint sits <see cref="EyeOffset"/> behind and below it in the head's frame, scaled
    /// by the body's height (the trainer synthesises its HMD with the same offset: Training~/egomdm_train/devices.py).
    /// </summary>
    internal static class HeadAnchor
    {
        /// <summary>Eyes' midpoint in the head joint's frame at <see cref="NominalHeight"/>: up and forward (m).</summary>
        public static Vec3 EyeOffset => new Vec3(0f, 0.08f, 0.09f);

        /// <summary>Body height (m) at which <see cref="EyeOffset"/> applies unscaled.</summary>
        public const float NominalHeight = 1.70f;

        /// <summary>The head joint implied by an HMD pose on a body of this shape; NaN when the pose is not finite
        /// (the decoder then anchors nothing).</summary>
        public static Vec3 HeadFromHmd(Vec3 hmdPosition, Quat hmdRotation, in BodyShape shape)
        {
            if (!hmdPosition.IsFinite || !hmdRotation.IsFinite || hmdRotation.LengthSquared < 1e-12f)
                return new Vec3(float.NaN, float.NaN, float.NaN);
            BodyShape body = shape.IsValid ? shape : BodyShape.Default;
            float scale = body.Height / NominalHeight;
            return hmdPosition - Quat.NormalizeSafe(hmdRotation) * (EyeOffset * scale);
        }
    }
}
