namespace EgoMDM.Editor
{
    /// <summary>The largest error a baked clip's reduced curves may have against the replayed frames.</summary>
    public struct BakeSettings
    {
        public const float DefaultPositionError = 0.001f;
        public const float DefaultRotationErrorDegrees = 0.5f;
        public const float DefaultMuscleError = 0.002f;

        /// <summary>The body's root position, metres per axis.</summary>
        public float positionError;
        /// <summary>The body's root rotation, degrees.</summary>
        public float rotationErrorDegrees;
        /// <summary>Each muscle, in muscle units (-1..1 spans the muscle's range).</summary>
        public float muscleError;

        public static BakeSettings Default => new BakeSettings
        {
            positionError = DefaultPositionError,
            rotationErrorDegrees = DefaultRotationErrorDegrees,
            muscleError = DefaultMuscleError,
        };
    }
}
