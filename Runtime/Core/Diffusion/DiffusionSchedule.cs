using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The cosine noise schedule of model.md (Nichol and Dhariwal), tabulated once in double precision so the
    /// sampler matches the trainer's table to the last digit that float inputs can see.
    /// Build it once (it allocates its tables) and pass it by <c>in</c> on the per-frame path.
    /// </summary>
    internal readonly struct DiffusionSchedule
    {
        public const int DefaultSteps = 1000;
        /// <summary>Nichol and Dhariwal's offset that keeps beta_0 from vanishing.</summary>
        public const double CosineOffset = 0.008;
        public const double MaxBeta = 0.999;

        readonly double[] _alphaBar;
        readonly double[] _sqrtAlphaBar;
        readonly double[] _sqrtOneMinusAlphaBar;

        DiffusionSchedule(double[] alphaBar)
        {
            _alphaBar = alphaBar;
            _sqrtAlphaBar = new double[alphaBar.Length];
            _sqrtOneMinusAlphaBar = new double[alphaBar.Length];
            for (int t = 0; t < alphaBar.Length; t++)
            {
                _sqrtAlphaBar[t] = System.Math.Sqrt(alphaBar[t]);
                _sqrtOneMinusAlphaBar[t] = System.Math.Sqrt(1.0 - alphaBar[t]);
            }
        }

        /// <summary>
        /// f(t) = cos((t/T + 0.008) / 1.008 * pi/2)^2, beta_t = min(1 - f(t+1)/f(t), 0.999),
        /// alphaBar_t = prod_{i&lt;=t} (1 - beta_i), t = 0..T-1. A non-positive T falls back to 1000.
        /// </summary>
        public static DiffusionSchedule Cosine(int steps = DefaultSteps)
        {
            if (steps <= 0) steps = DefaultSteps;
            var alphaBar = new double[steps];
            double product = 1.0;
            for (int t = 0; t < steps; t++)
            {
                double beta = 1.0 - CosineF(t + 1, steps) / CosineF(t, steps);
                if (beta > MaxBeta) beta = MaxBeta;
                product *= 1.0 - beta;
                alphaBar[t] = product;
            }
            return new DiffusionSchedule(alphaBar);
        }

        static double CosineF(int t, int steps)
        {
            double c = System.Math.Cos(((double)t / steps + CosineOffset) / (1.0 + CosineOffset) * System.Math.PI * 0.5);
            return c * c;
        }

        /// <summary>T, the number of training steps; 0 for a default-constructed schedule.</summary>
        public int Steps => _alphaBar == null ? 0 : _alphaBar.Length;
        public bool IsCreated => _alphaBar != null;

        public double AlphaBar(int t) => _alphaBar[t];
        public double SqrtAlphaBar(int t) => _sqrtAlphaBar[t];
        public double SqrtOneMinusAlphaBar(int t) => _sqrtOneMinusAlphaBar[t];

        /// <summary>The alphaBar table, for export and tests.</summary>
        public ReadOnlySpan<double> AlphaBarTable => _alphaBar;
    }
}
