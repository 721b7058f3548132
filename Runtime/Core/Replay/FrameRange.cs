using System;

namespace EgoMDM.Core
{
    /// <summary>A half-open range of replay frames, [<see cref="Start"/>, <see cref="End"/>).</summary>
    [Serializable]
    public readonly struct FrameRange : IEquatable<FrameRange>
    {
        public readonly int Start;
        /// <summary>One past the last frame.</summary>
        public readonly int End;

        /// <summary>An empty or reversed range (end before start) is refused (ArgumentException), as is a negative start.</summary>
        public FrameRange(int start, int end)
        {
            if (start < 0) throw new ArgumentOutOfRangeException(nameof(start), start, "a frame range starts at frame 0 or later");
            if (end <= start) throw new ArgumentException($"a frame range ends after it starts: [{start}, {end}) is empty or reversed", nameof(end));
            Start = start;
            End = end;
        }

        /// <summary>From the first frame to the last frame, both included.</summary>
        public static FrameRange Inclusive(int first, int last) => new FrameRange(first, last + 1);

        public int Count => End - Start;
        public bool Contains(int frame) => frame >= Start && frame < End;
        public bool Overlaps(FrameRange o) => Start < o.End && o.Start < End;

        public bool Equals(FrameRange o) => Start == o.Start && End == o.End;
        public override bool Equals(object obj) => obj is FrameRange o && Equals(o);
        public override int GetHashCode() => HashCode.Combine(Start, End);
        public override string ToString() => $"[{Start}, {End})";
    }
}
