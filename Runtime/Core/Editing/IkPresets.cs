using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Named IK starting points for the inspector's preset menu. Each is <see cref="IkSettings.Default"/> with a
    /// few fields changed for a use: a seated user (the legs are guessed, so plant the feet hard and keep the knees
    /// bent), stiff legs (knees that bend little: long coats, a robot), loose arms (a softer reach near full
    /// extension, for controllers that jitter at arm's length).
    /// </summary>
    public static class IkPresets
    {
        public static readonly string[] Names = { "Default", "Seated", "Stiff legs", "Loose arms" };

        /// <summary>The preset of that name (case-insensitive); false and the default for an unknown name.</summary>
        public static bool TryGet(string name, out IkSettings settings)
        {
            settings = IkSettings.Default;
            switch (name?.Trim().ToLowerInvariant())
            {
                case "default":
                    return true;
                case "seated":
                    settings.footPlantWeight = 1f;
                    settings.leftLeg.minBendDegrees = settings.rightLeg.minBendDegrees = 60f;
                    return true;
                case "stiff legs":
                    settings.leftLeg.maxBendDegrees = settings.rightLeg.maxBendDegrees = 30f;
                    return true;
                case "loose arms":
                    settings.leftArm.softness = settings.rightArm.softness = 0.1f;
                    settings.leftArm.maxReach = settings.rightArm.maxReach = 0.98f;
                    return true;
                default:
                    return false;
            }
        }

        public static IkSettings Get(string name) =>
            TryGet(name, out IkSettings s) ? s : throw new ArgumentException($"no IK preset named '{name}' (known: {string.Join(", ", Names)})", nameof(name));

        /// <summary>The name of the preset the settings equal, or null when they are custom.</summary>
        public static string NameOf(in IkSettings settings)
        {
            foreach (string n in Names)
                if (Equal(Get(n), settings)) return n;
            return null;
        }

        static bool Equal(in IkSettings a, in IkSettings b) =>
            Equal(a.leftArm, b.leftArm) && Equal(a.rightArm, b.rightArm) && Equal(a.leftLeg, b.leftLeg) && Equal(a.rightLeg, b.rightLeg) &&
            a.headAnchorWeight == b.headAnchorWeight && a.footPlantWeight == b.footPlantWeight;

        static bool Equal(in LimbSettings a, in LimbSettings b) =>
            a.targetWeight == b.targetWeight && a.minBendDegrees == b.minBendDegrees && a.maxBendDegrees == b.maxBendDegrees &&
            a.maxReach == b.maxReach && a.softness == b.softness;
    }
}
