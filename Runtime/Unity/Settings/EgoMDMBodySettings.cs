using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// How an <see cref="EgoMDMBody"/> samples, solves and fits the user: the serialised half of the core's
    /// <see cref="BodyTrackerSettings"/> plus the device and avatar options. A zero sampling step count, IK
    /// block or height means the default; <see cref="Default"/> is what the component and the prefab start with.
    /// </summary>
    [Serializable]
    public struct EgoMDMBodySettings
    {
        [Tooltip("DDIM steps per 60 Hz tick (more is smoother and slower); 0 takes the model's default.")]
        [Range(0, 50)]
        public int samplingSteps;

        [Tooltip("Seed of the sampling noise; two avatars with the same seed and the same motion move alike.")]
        public int noiseSeed;

        [Tooltip("Share of the sampling noise redrawn each tick: 0 keeps one draw (smooth), 1 draws anew every tick.")]
        [Range(0f, 1f)]
        public float noiseRefresh;

        [Tooltip("Limb IK limits and weights, the head anchor to the headset and the foot plant (soft reach per limb).")]
        public IkSettings ik;

        [Tooltip("The user's height in metres; 0 uses the default body. Set it here, with EgoMDMBody.SetUserHeight, or measure it standing with EgoMDMBody.StartHeightCalibration.")]
        [Min(0f)]
        public float userHeight;

        [Tooltip("The controllers' grip-to-wrist offsets: which controller model the user holds.")]
        public ControllerProfile controllerProfile;

        [Tooltip("Scale the avatar to the user's height, or keep the avatar's proportions and fit the pose to it.")]
        public RetargetMode retargetMode;

        [Tooltip("How far behind the newest tick the avatar is shown (s), so that it can interpolate between ticks; one tick (1/60 s) is smooth.")]
        [Range(0f, 0.1f)]
        public float displayDelay;

        public const float DefaultDisplayDelay = 1f / 60f;

        public static EgoMDMBodySettings Default => new EgoMDMBodySettings
        {
            samplingSteps = 0,
            noiseSeed = 0,
            noiseRefresh = 0f,
            ik = IkSettings.Default,
            userHeight = 0f,
            controllerProfile = ControllerProfile.Generic,
            retargetMode = RetargetMode.ScaleAvatarToUser,
            displayDelay = DefaultDisplayDelay,
        };

        /// <summary>The user's body: the default body scaled to <see cref="userHeight"/>
        /// (<see cref="HeightCalibration.TryFromHeight"/>); the default body for 0. False with the reason for a height
        /// the core refuses (then <paramref name="shape"/> is the default body).</summary>
        public readonly bool TryGetUserShape(out BodyShape shape, out string error)
        {
            error = null;
            shape = BodyShape.Default;
            if (userHeight == 0f) return true;
            return HeightCalibration.TryFromHeight(userHeight, out shape, out error);
        }

        public readonly BodyShape UserShape() => TryGetUserShape(out BodyShape shape, out _) ? shape : BodyShape.Default;

        /// <summary>The core tracker's settings for these (the input guards keep the core's defaults).</summary>
        public readonly BodyTrackerSettings ToTrackerSettings()
        {
            BodyTrackerSettings s = BodyTrackerSettings.For(UserShape());
            s.samplingSteps = samplingSteps;
            s.noiseSeed = unchecked((ulong)(uint)noiseSeed);
            s.noiseRefresh = noiseRefresh;
            s.ik = ik;
            return s;
        }

        public readonly float SanitizedDisplayDelay =>
            float.IsFinite(displayDelay) && displayDelay > 0f ? Math.Min(displayDelay, 0.1f) : 0f;
    }
}
