using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// One input or output of the exported graphs: its name and its width; every tensor is float32 of shape
    /// [batch, width] with a dynamic batch (model.md). Backends bind by <see cref="name"/> and size buffers with
    /// <see cref="Length"/>.
    /// </summary>
    public readonly struct TensorSpec
    {
        public const int Rank = 2;

        public readonly string name;
        public readonly int width;

        public TensorSpec(string name, int width)
        {
            this.name = name;
            this.width = width;
        }

        /// <summary>Floats of a batch of <paramref name="batch"/> rows.</summary>
        public int Length(int batch) => batch * width;

        /// <summary>The row of batch entry <paramref name="index"/> in a buffer of this tensor.</summary>
        public Span<float> Row(Span<float> buffer, int index) => buffer.Slice(index * width, width);

        /// <summary>
        /// Checks a declared tensor (element type float32 or not, dimensions with -1 for a dynamic one) against this
        /// spec; null when it fits, else one sentence saying what differs. The batch may be dynamic or fixed at 1.
        /// </summary>
        public string Check(string role, bool isFloat32, ReadOnlySpan<int> dims)
        {
            if (!isFloat32) return $"{role} '{name}' is not a float32 tensor (model.md expects float32).";
            if (dims.Length != Rank) return $"{role} '{name}' has rank {dims.Length}, expected [batch, {width}].";
            if (dims[1] != width) return $"{role} '{name}' has width {dims[1]}, expected {width}.";
            if (dims[0] > 1) return $"{role} '{name}' has a fixed batch of {dims[0]}; the batch dimension must be dynamic (or 1).";
            return null;
        }

        public override string ToString() => $"{name} [batch, {width}]";
    }
}
