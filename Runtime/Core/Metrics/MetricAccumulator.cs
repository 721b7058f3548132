using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// Streams the seed's metrics over many sequences one frame at a time, keeping only the last three predicted
    /// frames and the last ground-truth frame, so an evaluation over many sessions needs no big arrays.
    /// Every metric is a mean over all its (joint, frame) terms of all sequences (no per-sequence averaging),
    /// identical to Training~/egomdm_train/metrics.py. Positions are metres at 60 fps; dt = 1/60.
    /// <list type="bullet">
    /// <item>PE of a group G (MPJPE all 22, UPE, LPE, HPE, RPE of body-model.md): mean over j in G and frames of
    /// 100 |p_j - g_j| (cm).</item>
    /// <item>MPJVE: mean over joints and frames t &gt;= 1 of 100 |(p_t - p_{t-1}) - (g_t - g_{t-1})| / dt (cm/s).</item>
    /// <item>Jitter: mean over joints and frames t &gt;= 3 of |p_t - 3 p_{t-1} + 3 p_{t-2} - p_{t-3}| / dt^3 / 100
    /// (10^2 m/s^3).</item>
    /// <item>Skate: mean over (j in 7, 8, 10, 11; t &gt;= 1) with |g_t - g_{t-1}| &lt; 0.01 m of
    /// 100 |(p_t - p_{t-1}).xz| (cm).</item>
    /// <item>Ground: per frame h = min_j p_j.y; penetration = mean 100 max(-h, 0), floating = mean 100 max(h, 0);
    /// Ground = (penetration + floating) / 2 (cm).</item>
    /// <item>HPE-masked: mean over frames where the left (right) controller position is masked of 100 |p - g| of
    /// joint 20 (21) (cm).</item>
    /// </list>
    /// t counts frames within the current sequence: derivatives never cross <see cref="BeginSequence"/>.
    /// A frame with a non-finite position or fewer than 22 joints is skipped and also restarts the derivative
    /// chain (counted in <see cref="MetricResults.skippedFrames"/>).
    /// <para>Beside the prediction's figures it keeps the ground truth's own (<see cref="GroundTruthResult"/>: the
    /// same formulas with the ground truth as the prediction, over the same frames), so a Jitter, Skate or Ground
    /// can be read against the motion's own: mocap interpolated to 60 fps has a Jitter of its own, and no
    /// prediction is expected to be smoother than the motion it follows.</para>
    /// </summary>
    public sealed class MetricAccumulator
    {
        public const int Joints = Skeleton.JointCount;
        public const double Fps = 60.0;
        public const double ContactThreshold = 0.01;
        const double Cm = 100.0;

        static readonly int[] FootJoints = { 7, 8, 10, 11 };

        // Ring of the last three predicted frames and the last ground-truth frame, x y z per joint.
        readonly double[] _pred = new double[3 * Joints * 3];
        readonly double[] _prevGt = new double[Joints * 3];
        int _history; // consecutive valid frames seen in this sequence (capped at 3)
        int _newest;  // ring slot of the newest predicted frame

        // The ground truth scored against itself, fed the frames this one accepts (null inside that one).
        readonly MetricAccumulator _groundTruth;

        public MetricAccumulator() : this(true) { }

        MetricAccumulator(bool withGroundTruth)
        {
            if (withGroundTruth) _groundTruth = new MetricAccumulator(false);
        }

        double _pe, _upe, _lpe, _hpe, _rpe, _vel, _jit, _skate, _pen, _flo, _maskedHand;
        long _frames, _velTerms, _jitTerms, _skateTerms, _maskedTerms, _skipped;

        /// <summary>Starts a new sequence: the next frame has no predecessor. Totals are kept.</summary>
        public void BeginSequence()
        {
            _history = 0;
            _groundTruth?.BeginSequence();
        }

        /// <summary>Forgets everything.</summary>
        public void Clear()
        {
            _groundTruth?.Clear();
            _history = 0;
            _pe = _upe = _lpe = _hpe = _rpe = _vel = _jit = _skate = _pen = _flo = _maskedHand = 0;
            _frames = _velTerms = _jitTerms = _skateTerms = _maskedTerms = _skipped = 0;
        }

        /// <summary>
        /// Adds one frame of the current sequence: predicted and ground-truth global joint positions (22 each, m)
        /// and whether each controller's position was tracked (for HPE-masked).
        /// </summary>
        public void Add(ReadOnlySpan<Vec3> pred, ReadOnlySpan<Vec3> gt, bool leftTracked = true, bool rightTracked = true)
        {
            if (pred.Length < Joints || gt.Length < Joints || !AllFinite(pred) || !AllFinite(gt))
            {
                _skipped++;
                _history = 0;
                _groundTruth?.BeginSequence();
                return;
            }
            _groundTruth?.Add(gt, gt, leftTracked, rightTracked);

            double pe = 0, upe = 0, lpe = 0, minY = double.PositiveInfinity;
            for (int j = 0; j < Joints; j++)
            {
                double d = Distance(pred[j], gt[j]);
                pe += d;
                if (IsLower(j)) lpe += d; else upe += d;
                if (pred[j].y < minY) minY = pred[j].y;
            }
            _pe += Cm * pe / Joints;
            _upe += Cm * upe / 14.0;
            _lpe += Cm * lpe / 8.0;
            double dl = Distance(pred[20], gt[20]), dr = Distance(pred[21], gt[21]);
            _hpe += Cm * 0.5 * (dl + dr);
            _rpe += Cm * Distance(pred[0], gt[0]);
            if (!leftTracked) { _maskedHand += Cm * dl; _maskedTerms++; }
            if (!rightTracked) { _maskedHand += Cm * dr; _maskedTerms++; }
            if (minY < 0) _pen -= Cm * minY; else _flo += Cm * minY;
            _frames++;

            int prev1 = _newest, prev2 = (_newest + 2) % 3, prev3 = (_newest + 1) % 3;
            if (_history >= 1)
            {
                for (int j = 0; j < Joints; j++)
                {
                    int o = 3 * j;
                    double dx = (pred[j].x - P(prev1, o)) - (gt[j].x - _prevGt[o]);
                    double dy = (pred[j].y - P(prev1, o + 1)) - (gt[j].y - _prevGt[o + 1]);
                    double dz = (pred[j].z - P(prev1, o + 2)) - (gt[j].z - _prevGt[o + 2]);
                    _vel += Cm * Fps * System.Math.Sqrt(dx * dx + dy * dy + dz * dz);
                }
                _velTerms += Joints;
                for (int f = 0; f < FootJoints.Length; f++)
                {
                    int j = FootJoints[f], o = 3 * j;
                    double gx = gt[j].x - _prevGt[o], gy = gt[j].y - _prevGt[o + 1], gz = gt[j].z - _prevGt[o + 2];
                    if (!(gx * gx + gy * gy + gz * gz < ContactThreshold * ContactThreshold)) continue;
                    double px = pred[j].x - P(prev1, o), pz = pred[j].z - P(prev1, o + 2);
                    _skate += Cm * System.Math.Sqrt(px * px + pz * pz);
                    _skateTerms++;
                }
            }
            if (_history >= 3)
            {
                const double scale = Fps * Fps * Fps / 100.0;
                for (int j = 0; j < Joints; j++)
                {
                    int o = 3 * j;
                    double jx = pred[j].x - 3 * P(prev1, o) + 3 * P(prev2, o) - P(prev3, o);
                    double jy = pred[j].y - 3 * P(prev1, o + 1) + 3 * P(prev2, o + 1) - P(prev3, o + 1);
                    double jz = pred[j].z - 3 * P(prev1, o + 2) + 3 * P(prev2, o + 2) - P(prev3, o + 2);
                    _jit += scale * System.Math.Sqrt(jx * jx + jy * jy + jz * jz);
                }
                _jitTerms += Joints;
            }

            // The slot of the oldest frame (prev3) receives the newest.
            _newest = prev3;
            int baseIndex = _newest * Joints * 3;
            for (int j = 0; j < Joints; j++)
            {
                _pred[baseIndex + 3 * j] = pred[j].x;
                _pred[baseIndex + 3 * j + 1] = pred[j].y;
                _pred[baseIndex + 3 * j + 2] = pred[j].z;
                _prevGt[3 * j] = gt[j].x;
                _prevGt[3 * j + 1] = gt[j].y;
                _prevGt[3 * j + 2] = gt[j].z;
            }
            if (_history < 3) _history++;
        }

        /// <summary>The metrics over everything added since construction or <see cref="Clear"/>.</summary>
        public MetricResults Result()
        {
            var r = new MetricResults
            {
                frames = _frames, velocityTerms = _velTerms, jitterTerms = _jitTerms, skateTerms = _skateTerms,
                maskedHandTerms = _maskedTerms, skippedFrames = _skipped,
            };
            if (_frames > 0)
            {
                r.mpjpe = _pe / _frames; r.upe = _upe / _frames; r.lpe = _lpe / _frames;
                r.hpe = _hpe / _frames; r.rpe = _rpe / _frames;
                r.penetration = _pen / _frames; r.floating = _flo / _frames;
                r.ground = 0.5 * (r.penetration + r.floating);
            }
            if (_velTerms > 0) r.mpjve = _vel / _velTerms;
            if (_jitTerms > 0) r.jitter = _jit / _jitTerms;
            if (_skateTerms > 0) r.skate = _skate / _skateTerms;
            if (_maskedTerms > 0) r.hpeMasked = _maskedHand / _maskedTerms;
            return r;
        }

        /// <summary>The ground truth's own metrics over the same frames as <see cref="Result"/>: its Jitter, Skate
        /// and Ground are the motion's own (its position and velocity errors are 0 by construction).</summary>
        public MetricResults GroundTruthResult() => _groundTruth != null ? _groundTruth.Result() : default;

        double P(int slot, int offset) => _pred[slot * Joints * 3 + offset];

        static bool IsLower(int j) => j == 1 || j == 2 || j == 4 || j == 5 || j == 7 || j == 8 || j == 10 || j == 11;

        static double Distance(Vec3 a, Vec3 b)
        {
            double dx = (double)a.x - b.x, dy = (double)a.y - b.y, dz = (double)a.z - b.z;
            return System.Math.Sqrt(dx * dx + dy * dy + dz * dz);
        }

        static bool AllFinite(ReadOnlySpan<Vec3> v)
        {
            for (int i = 0; i < Joints; i++) if (!v[i].IsFinite) return false;
            return true;
        }
    }
}
