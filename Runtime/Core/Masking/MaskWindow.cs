using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// What one masking window drew: the case and, for <see cref="MaskMode.Segments"/>, each controller's masked
    /// frames <c>[start, start + length)</c>. Length 0 means that controller is not masked by a segment.
    /// </summary>
    [Serializable]
    internal struct MaskWindow
    {
        public MaskMode mode;
        public int frames;
        public int leftStart, leftLength;
        public int rightStart, rightLength;

        /// <summary>Whether the given controller (0 left, 1 right) is tracked at <paramref name="frame"/> of the window.</summary>
        public bool IsTracked(int controller, int frame)
        {
            if (mode == MaskMode.None) return true;
            if (mode == MaskMode.Both) return false;
            int start = controller == 0 ? leftStart : rightStart;
            int length = controller == 0 ? leftLength : rightLength;
            return frame < start || frame >= start + length;
        }
    }
}
