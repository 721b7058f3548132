namespace EgoMDM.Core
{
    /// <summary>Offsets of the blocks of the 69-float condition vector (signals.md, "Condition vector").</summary>
    public static class ConditionLayout
    {
        public const int Size = 69;

        // "rest" block (always present)
        public const int RestStart = 0;
        public const int RestSize = 33;
        public const int HeadPosition = 0;
        public const int HeadRot6D = 3;
        public const int HeadLinearVelocity = 9;
        public const int HeadAngularVelocity = 12;
        public const int LeftRot6D = 15;
        public const int LeftAngularVelocity = 21;
        public const int RightRot6D = 24;
        public const int RightAngularVelocity = 30;

        // controller position components (zero when masked)
        public const int LeftPositionStart = 33;
        public const int LeftPosition = 33;
        public const int LeftLinearVelocity = 36;
        public const int RightPositionStart = 39;
        public const int RightPosition = 39;
        public const int RightLinearVelocity = 42;
        public const int PositionComponentSize = 6;

        // mask m (1 tracked, 0 masked)
        public const int MaskStart = 45;
        public const int LeftMask = 45;
        public const int RightMask = 46;

        // body: height then bone lengths L_1..L_21
        public const int BodyStart = 47;
        public const int BodySize = 22;
        public const int Height = 47;
    }
}
