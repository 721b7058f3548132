namespace EgoMDM.Core
{
    /// <summary>An animation key with Hermite tangents (value per second), as Unity's Keyframe holds one.</summary>
    public readonly struct CurveKey
    {
        public readonly float Time, Value, InTangent, OutTangent;

        public CurveKey(float time, float value, float inTangent, float outTangent)
        {
            Time = time;
            Value = value;
            InTangent = inTangent;
            OutTangent = outTangent;
        }

        /// <summary>The cubic Hermite curve between two keys at time t, as the animation system evaluates it.</summary>
        public static float Evaluate(in CurveKey a, in CurveKey b, float t)
        {
            float dt = b.Time - a.Time;
            if (!(dt > 0f)) return a.Value;
            float s = (t - a.Time) / dt, s2 = s * s, s3 = s2 * s;
            float h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
            return h00 * a.Value + h10 * dt * a.OutTangent + h01 * b.Value + h11 * dt * b.InTangent;
        }
    }
}
