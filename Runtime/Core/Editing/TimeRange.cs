namespace EgoMDM.Core
{
    /// <summary>A span of session time [Start, End] in seconds.</summary>
    public readonly struct TimeRange
    {
        public readonly double Start;
        public readonly double End;

        public TimeRange(double start, double end)
        {
            Start = start;
            End = end;
        }

        public double Duration => End - Start;

        /// <summary>The span as fractions of [from, to] clamped to [0, 1] (a timeline bar's left and right edges).</summary>
        public void Normalize(double from, double to, out float left, out float right)
        {
            double span = to - from;
            if (!(span > 0)) { left = right = 0f; return; }
            left = (float)System.Math.Max(0.0, System.Math.Min(1.0, (Start - from) / span));
            right = (float)System.Math.Max(0.0, System.Math.Min(1.0, (End - from) / span));
        }

        public override string ToString() =>
            System.FormattableString.Invariant($"{Start:0.###} s to {End:0.###} s");
    }
}
