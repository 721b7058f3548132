using System;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>Evaluation masking of the controllers' positions, per ground-truth frame (<see cref="MaskingMode"/>).</summary>
    public static class ControllerMasking
    {
        public static MaskingMode Parse(string text)
        {
            switch (text)
            {
                case "none": return MaskingMode.None;
                case "seed": return MaskingMode.Seed;
                case "left": return MaskingMode.Left;
                case "right": return MaskingMode.Right;
                case "both": return MaskingMode.Both;
                default: throw CliError.Usage($"--masking must be none|seed|left|right|both, got '{text}'.");
            }
        }

        public static string Name(MaskingMode mode) => mode.ToString().ToLowerInvariant();

        /// <summary>Tracked flags (left, right) per frame; true = the evaluation keeps the controller's position.</summary>
        public static void Fill(MaskingMode mode, ulong seed, bool[] left, bool[] right)
        {
            int n = left.Length;
            switch (mode)
            {
                case MaskingMode.Seed:
                    var rng = new Pcg32(seed);
                    MaskGenerator.DrawSequence(ref rng, left, right);
                    break;
                default:
                    for (int i = 0; i < n; i++)
                    {
                        left[i] = mode != MaskingMode.Left && mode != MaskingMode.Both;
                        right[i] = mode != MaskingMode.Right && mode != MaskingMode.Both;
                    }
                    break;
            }
        }
    }
}
