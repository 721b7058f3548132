using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Offsets of the blocks of the 125-float sample x (model.md, "Sample layout"); everything is in frame t's
    /// canonical frame. The joint tables give, per block, which joint each consecutive entry belongs to.
    /// </summary>
    public static class SampleLayout
    {
        public const int Size = 125;

        /// <summary>4 contact probabilities: L_ankle, R_ankle, L_foot, R_foot.</summary>
        public const int Contacts = 0;
        public const int ContactCount = 4;
        /// <summary>Pelvis position (3), canonical.</summary>
        public const int PelvisPosition = 4;
        /// <summary>rot6d (6 each) of the pelvis (canonical global) then the local rotations of the torso joints.</summary>
        public const int TorsoRotations = 7;
        public const int TorsoRotationCount = 8;
        /// <summary>rot6d local rotations (6 each) of the wrists and ankles.</summary>
        public const int EndRotations = 55;
        public const int EndRotationCount = 4;
        /// <summary>Positions relative to the pelvis (3 each), canonical axes.</summary>
        public const int RelativePositions = 79;
        public const int RelativePositionCount = 8;
        /// <summary>Wrist in its controller's frame (3 each), left then right.</summary>
        public const int WristInController = 103;
        /// <summary>Twist (cos, sin) pairs.</summary>
        public const int Twists = 109;
        public const int TwistCount = 8;

        static readonly int[] ContactJointTable = { 7, 8, 10, 11 };
        static readonly int[] TorsoJointTable = { 0, 3, 6, 9, 12, 15, 13, 14 };
        static readonly int[] EndJointTable = { 20, 21, 7, 8 };
        static readonly int[] RelativeJointTable = { 18, 19, 20, 21, 4, 5, 7, 8 };
        static readonly int[] TwistJointTable = { 16, 17, 18, 19, 1, 2, 4, 5 };

        public static ReadOnlySpan<int> ContactJoints => ContactJointTable;
        /// <summary>pelvis, spine1, spine2, spine3, neck, head, L_collar, R_collar.</summary>
        public static ReadOnlySpan<int> TorsoJoints => TorsoJointTable;
        /// <summary>L_wrist, R_wrist, L_ankle, R_ankle.</summary>
        public static ReadOnlySpan<int> EndJoints => EndJointTable;
        /// <summary>L_elbow, R_elbow, L_wrist, R_wrist, L_knee, R_knee, L_ankle, R_ankle.</summary>
        public static ReadOnlySpan<int> RelativeJoints => RelativeJointTable;
        /// <summary>L_shoulder, R_shoulder, L_elbow, R_elbow, L_hip, R_hip, L_knee, R_knee.</summary>
        public static ReadOnlySpan<int> TwistJoints => TwistJointTable;

        // Index accessors read the static tables directly (what Burst supports); the span properties above are for
        // managed callers.
        public static int ContactJoint(int index) => ContactJointTable[index];
        public static int TorsoJoint(int index) => TorsoJointTable[index];
        public static int EndJoint(int index) => EndJointTable[index];
        public static int RelativeJoint(int index) => RelativeJointTable[index];
        public static int TwistJoint(int index) => TwistJointTable[index];

        /// <summary>Start of the rot6d block of a torso (index into <see cref="TorsoJoints"/>) joint.</summary>
        public static int TorsoRotation(int index) => TorsoRotations + 6 * index;
        public static int EndRotation(int index) => EndRotations + 6 * index;
        public static int RelativePosition(int index) => RelativePositions + 3 * index;
        public static int Twist(int index) => Twists + 2 * index;
        /// <summary>Start of the wrist-in-controller block of side 0 (left) or 1 (right).</summary>
        public static int WristInControllerOf(int side) => WristInController + 3 * side;

        /// <summary>Index in <see cref="RelativeJoints"/> of a joint, -1 if it has no relative position.</summary>
        public static int RelativeIndexOf(int joint)
        {
            for (int i = 0; i < RelativePositionCount; i++) if (RelativeJointTable[i] == joint) return i;
            return -1;
        }

        /// <summary>Index in <see cref="TwistJoints"/> of a joint, -1 if it has no twist.</summary>
        public static int TwistIndexOf(int joint)
        {
            for (int i = 0; i < TwistCount; i++) if (TwistJointTable[i] == joint) return i;
            return -1;
        }
    }
}
