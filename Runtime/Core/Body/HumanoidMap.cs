namespace EgoMDM.Core
{
    /// <summary>
    /// The Mecanim <c>HumanBodyBones</c> member each joint drives (body-model.md), by name so that the core needs no
    /// engine types; the Unity layer parses it with <c>Enum.Parse</c> once.
    /// </summary>
    public static class HumanoidMap
    {
        /// <summary>HumanBodyBones name of a joint; null outside 0..21.</summary>
        public static string BoneName(int joint)
        {
            switch (joint)
            {
                case 0: return "Hips";
                case 1: return "LeftUpperLeg";
                case 2: return "RightUpperLeg";
                case 3: return "Spine";
                case 4: return "LeftLowerLeg";
                case 5: return "RightLowerLeg";
                case 6: return "Chest";
                case 7: return "LeftFoot";
                case 8: return "RightFoot";
                case 9: return "UpperChest";
                case 10: return "LeftToes";
                case 11: return "RightToes";
                case 12: return "Neck";
                case 13: return "LeftShoulder";
                case 14: return "RightShoulder";
                case 15: return "Head";
                case 16: return "LeftUpperArm";
                case 17: return "RightUpperArm";
                case 18: return "LeftLowerArm";
                case 19: return "RightLowerArm";
                case 20: return "LeftHand";
                case 21: return "RightHand";
                default: return null;
            }
        }

        public static string BoneName(Joint joint) => BoneName((int)joint);
    }
}
