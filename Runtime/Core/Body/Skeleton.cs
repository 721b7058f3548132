using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The joint table of body-model.md as static read-only data: parents, main children, rest directions, frame
    /// hints, metric groups and IK limbs. Plain static readonly arrays of primitives, which Burst reads as
    /// constants; joints are ordered so that every parent precedes its children.
    /// </summary>
    public static class Skeleton
    {
        public const int JointCount = 22;
        public const int LimbCount = 4;

        static readonly int[] Parents = { -1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19 };

        static readonly int[] MainChildren = { 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, -1, -1, 15, 16, 17, -1, 18, 19, 20, 21, -1, -1 };

        // Rest direction of each joint's main child, x y z per joint; zero for leaves.
        static readonly float[] RestDirections =
        {
            0, 1, 0,   0, -1, 0,   0, -1, 0,   0, 1, 0,   0, -1, 0,   0, -1, 0,   0, 1, 0,   0, 0, 1,   0, 0, 1,
            0, 1, 0,   0, 0, 0,    0, 0, 0,    0, 1, 0,   -1, 0, 0,   1, 0, 0,    0, 0, 0,   -1, 0, 0,  1, 0, 0,
            -1, 0, 0,  1, 0, 0,    0, 0, 0,    0, 0, 0,
        };

        // Frame hint per joint (x y z): +Y for the ankles, +Z elsewhere; zero for leaves.
        static readonly float[] FrameHints =
        {
            0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 1, 0,   0, 1, 0,
            0, 0, 1,   0, 0, 0,   0, 0, 0,   0, 0, 1,   0, 0, 1,   0, 0, 1,   0, 0, 0,   0, 0, 1,   0, 0, 1,
            0, 0, 1,   0, 0, 1,   0, 0, 0,   0, 0, 0,
        };

        static readonly int[] UpperGroup = { 0, 3, 6, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21 };
        static readonly int[] LowerGroup = { 1, 2, 4, 5, 7, 8, 10, 11 };
        static readonly int[] HandGroup = { 20, 21 };
        static readonly int[] RootGroup = { 0 };

        // (parent, mid, child) per Limb.
        static readonly int[] LimbJoints = { 16, 18, 20, 17, 19, 21, 1, 4, 7, 2, 5, 8 };

        /// <summary>Parent index, -1 for the pelvis.</summary>
        public static int Parent(int joint) => Parents[joint];

        /// <summary>Main child index (the child whose offset defines the bone direction), -1 for leaves.</summary>
        public static int MainChild(int joint) => MainChildren[joint];

        /// <summary>True for joints whose offset lies exactly along their parent's rest direction.</summary>
        public static bool IsMainChild(int joint) => joint > 0 && MainChildren[Parents[joint]] == joint;

        public static bool IsLeaf(int joint) => MainChildren[joint] < 0;

        /// <summary>Unit rest direction of the joint's main child in the joint's frame; zero for leaves.</summary>
        public static Vec3 RestDirection(int joint) =>
            new Vec3(RestDirections[3 * joint], RestDirections[3 * joint + 1], RestDirections[3 * joint + 2]);

        /// <summary>The table's frame hint (retargeting's secondary axis); zero for leaves.</summary>
        public static Vec3 FrameHint(int joint) =>
            new Vec3(FrameHints[3 * joint], FrameHints[3 * joint + 1], FrameHints[3 * joint + 2]);

        /// <summary>Metric group "upper" (14 joints).</summary>
        public static ReadOnlySpan<int> UpperBody => UpperGroup;
        /// <summary>Metric group "lower" (8 joints).</summary>
        public static ReadOnlySpan<int> LowerBody => LowerGroup;
        /// <summary>Metric group "hands" (the wrists).</summary>
        public static ReadOnlySpan<int> Hands => HandGroup;
        /// <summary>Metric group "root" (the pelvis).</summary>
        public static ReadOnlySpan<int> Root => RootGroup;

        // Index accessors read the static tables directly, which Burst supports; the span properties suit managed code.
        public const int UpperBodyCount = 14;
        public const int LowerBodyCount = 8;
        public static int UpperBodyJoint(int index) => UpperGroup[index];
        public static int LowerBodyJoint(int index) => LowerGroup[index];

        public static int LimbParent(Limb limb) => LimbJoints[3 * (int)limb];
        public static int LimbMid(Limb limb) => LimbJoints[3 * (int)limb + 1];
        public static int LimbChild(Limb limb) => LimbJoints[3 * (int)limb + 2];
        public static bool IsArm(Limb limb) => limb == Limb.LeftArm || limb == Limb.RightArm;

        /// <summary>The contract's joint name (e.g. "L_hip"); "unknown" outside 0..21.</summary>
        public static string Name(int joint)
        {
            switch (joint)
            {
                case 0: return "pelvis";
                case 1: return "L_hip";
                case 2: return "R_hip";
                case 3: return "spine1";
                case 4: return "L_knee";
                case 5: return "R_knee";
                case 6: return "spine2";
                case 7: return "L_ankle";
                case 8: return "R_ankle";
                case 9: return "spine3";
                case 10: return "L_foot";
                case 11: return "R_foot";
                case 12: return "neck";
                case 13: return "L_collar";
                case 14: return "R_collar";
                case 15: return "head";
                case 16: return "L_shoulder";
                case 17: return "R_shoulder";
                case 18: return "L_elbow";
                case 19: return "R_elbow";
                case 20: return "L_wrist";
                case 21: return "R_wrist";
                default: return "unknown";
            }
        }

        /// <summary>Index of a contract joint name, -1 if unknown.</summary>
        public static int IndexOf(string name)
        {
            for (int j = 0; j < JointCount; j++)
                if (Name(j) == name) return j;
            return -1;
        }
    }
}
