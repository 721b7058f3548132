namespace EgoMDM.Core
{
    /// <summary>
    /// The property names a humanoid AnimationClip stores its curves under (what the Animation window shows): the
    /// body's root as RootT.x/y/z and RootQ.x/y/z/w, and one curve per muscle, named as HumanTrait.MuscleName names
    /// it except the fingers, which the clip names per hand ("Left Thumb 1 Stretched" is "LeftHand.Thumb.1 Stretched").
    /// </summary>
    public static class HumanoidCurveNames
    {
        public static readonly string[] RootPosition = { "RootT.x", "RootT.y", "RootT.z" };
        public static readonly string[] RootRotation = { "RootQ.x", "RootQ.y", "RootQ.z", "RootQ.w" };

        static readonly string[] Fingers = { "Thumb", "Index", "Middle", "Ring", "Little" };

        /// <summary>The clip property of a muscle given its HumanTrait.MuscleName.</summary>
        public static string OfMuscle(string muscleName)
        {
            if (string.IsNullOrEmpty(muscleName)) return muscleName;
            foreach (string side in new[] { "Left", "Right" })
            {
                if (!muscleName.StartsWith(side + " ", System.StringComparison.Ordinal)) continue;
                string rest = muscleName.Substring(side.Length + 1);
                foreach (string finger in Fingers)
                    if (rest.StartsWith(finger + " ", System.StringComparison.Ordinal))
                        return side + "Hand." + finger + "." + rest.Substring(finger.Length + 1);
            }
            return muscleName;
        }
    }
}
