using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Measures a standing user's height from the HMD: collects HMD samples (no allocation after construction),
    /// then over the last <see cref="WindowSeconds"/> takes the median HMD height, ignores samples further than
    /// <see cref="OutlierTolerance"/> from it (a tracking glitch, a nod), averages the rest and turns it into a
    /// height with <see cref="HeightCalibration.HeightFromEye"/> (the HMD's tilt included). Refuses, with a message,
    /// too short a window, a user who moves (too many outliers, the head wandering horizontally or tilted far from
    /// level) and heights outside <see cref="HeightCalibration.MinHeight"/>..<see cref="HeightCalibration.MaxHeight"/>.
    /// Heights are above y = 0: the tracking origin must be on the floor.
    /// </summary>
    public sealed class StandingHeightCalibrator
    {
        /// <summary>Seconds of standing that are measured (the newest samples).</summary>
        public double WindowSeconds { get; set; } = 1.0;
        /// <summary>Distance from the median HMD height beyond which a sample is ignored (m).</summary>
        public float OutlierTolerance { get; set; } = 0.03f;
        /// <summary>Largest share of the window's samples that may be outliers before the user counts as moving.</summary>
        public float MaxOutlierShare { get; set; } = 0.25f;
        /// <summary>Largest horizontal distance of the HMD from its mean position (m).</summary>
        public float MaxHorizontalTravel { get; set; } = 0.10f;
        /// <summary>Largest angle of the HMD's up axis from vertical (degrees): the user looks straight ahead.</summary>
        public float MaxTiltDegrees { get; set; } = 25f;
        /// <summary>Fewest samples in the window.</summary>
        public int MinSamples { get; set; } = 20;

        readonly double[] _time;
        readonly Vec3[] _position;
        readonly Quat[] _rotation;
        readonly float[] _scratch;
        int _start, _count;

        public StandingHeightCalibrator(int capacity = 1024)
        {
            if (capacity < 2) throw new ArgumentOutOfRangeException(nameof(capacity), "at least 2 samples");
            _time = new double[capacity];
            _position = new Vec3[capacity];
            _rotation = new Quat[capacity];
            _scratch = new float[capacity];
        }

        /// <summary>Samples held (the newest ones, at most the capacity).</summary>
        public int Count => _count;

        public void Clear() { _start = 0; _count = 0; }

        /// <summary>Adds an HMD sample; untracked, non-finite or out-of-order samples are ignored. No allocation.</summary>
        public void Add(in DevicePose hmd)
        {
            if (!hmd.isTracked || !hmd.position.IsFinite || !hmd.rotation.IsFinite) return;
            if (double.IsNaN(hmd.timestamp) || double.IsInfinity(hmd.timestamp)) return;
            if (_count > 0 && !(hmd.timestamp > _time[Index(_count - 1)])) return;
            int i;
            if (_count < _time.Length) { i = Index(_count); _count++; }
            else { i = _start; _start = (_start + 1) % _time.Length; }
            _time[i] = hmd.timestamp;
            _position[i] = hmd.position;
            _rotation[i] = Quat.NormalizeSafe(hmd.rotation);
        }

        int Index(int k) => (_start + k) % _time.Length;

        /// <summary>
        /// The height and body of the standing user over the window ending at the newest sample; false with the
        /// reason when the samples do not show someone standing still (then <paramref name="shape"/> is the default).
        /// </summary>
        public bool TryCalibrate(out BodyShape shape, out float height, out string error)
        {
            shape = BodyShape.Default;
            height = float.NaN;
            if (_count == 0) { error = "no tracked HMD sample yet: put the headset on and stand still."; return false; }
            double end = _time[Index(_count - 1)];
            int first = _count - 1;
            while (first > 0 && _time[Index(first - 1)] >= end - WindowSeconds) first--;
            int n = _count - first;
            double covered = end - _time[Index(first)];
            if (n < MinSamples || covered < 0.8 * WindowSeconds)
            {
                error = $"only {covered:0.00} s ({n} samples) of tracked HMD so far; stand still for {WindowSeconds:0.0} s.";
                return false;
            }

            // Each sample's height, already corrected for the HMD's tilt, so a slight nod does not count as moving.
            double cosMax = Math.Cos(MaxTiltDegrees * Math.PI / 180.0);
            double sx = 0, sz = 0;
            for (int k = 0; k < n; k++)
            {
                int i = Index(first + k);
                Vec3 up = _rotation[i] * Vec3.UnitY;
                if (up.y < cosMax)
                {
                    error = $"the headset is tilted {Math.Acos(Math.Min(1.0, Math.Max(-1.0, up.y))) * 180.0 / Math.PI:0} degrees from level; look straight ahead while standing.";
                    return false;
                }
                _scratch[k] = HeightCalibration.HeightFromEye(_position[i].y, _rotation[i]);
                sx += _position[i].x; sz += _position[i].z;
            }
            var mean = new Vec3((float)(sx / n), 0f, (float)(sz / n));
            for (int k = 0; k < n; k++)
            {
                Vec3 p = _position[Index(first + k)];
                float travel = MathF.Sqrt((p.x - mean.x) * (p.x - mean.x) + (p.z - mean.z) * (p.z - mean.z));
                if (travel > MaxHorizontalTravel)
                {
                    error = $"the headset moved {travel * 100f:0} cm sideways during the measurement; stand still.";
                    return false;
                }
            }

            Array.Sort(_scratch, 0, n);
            float median = (n & 1) == 1 ? _scratch[n / 2] : 0.5f * (_scratch[n / 2 - 1] + _scratch[n / 2]);
            double sum = 0;
            int kept = 0;
            for (int k = 0; k < n; k++)
                if (MathF.Abs(_scratch[k] - median) <= OutlierTolerance) { sum += _scratch[k]; kept++; }
            if (kept < (1f - MaxOutlierShare) * n)
            {
                error = $"the headset's height varied by more than {OutlierTolerance * 100f:0} cm in {n - kept} of {n} samples; stand still.";
                return false;
            }
            float h = (float)(sum / kept);
            if (!HeightCalibration.CheckHeight(h, "the measured height", out error)) return false;
            height = h;
            shape = HeightCalibration.Scaled(h);
            return true;
        }
    }
}
