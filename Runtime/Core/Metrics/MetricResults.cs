using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The seed's evaluation metrics (section 3) in its units; formulas in <see cref="MetricAccumulator"/> and
    /// Documentation~/metrics.md. Every value is a mean over its terms; a metric with no terms is 0 and its count
    /// 0 (e.g. HPE-masked when nothing was masked, Jitter for sequences under 4 frames), never NaN.
    /// </summary>
    [Serializable]
    public struct MetricResults
    {
        /// <summary>Mean per-joint position error over all 22 joints, cm, no alignment.</summary>
        public double mpjpe;
        /// <summary>Upper-body (14 joints) position error, cm.</summary>
        public double upe;
        /// <summary>Lower-body (8 joints) position error, cm.</summary>
        public double lpe;
        /// <summary>Hand (wrists 20, 21) position error, cm.</summary>
        public double hpe;
        /// <summary>Root (pelvis) position error, cm.</summary>
        public double rpe;
        /// <summary>Mean per-joint velocity error, cm/s.</summary>
        public double mpjve;
        /// <summary>Mean norm of the predicted third derivative, 10^2 m/s^3.</summary>
        public double jitter;
        /// <summary>Mean horizontal displacement of ankles and feet during ground-truth contact, cm.</summary>
        public double skate;
        /// <summary>(penetration + floating) / 2, cm.</summary>
        public double ground;
        /// <summary>Mean over frames of max(-min_j y, 0), cm.</summary>
        public double penetration;
        /// <summary>Mean over frames of max(min_j y, 0), cm.</summary>
        public double floating;
        /// <summary>Hand position error over the frames where that hand's controller position was masked, cm.</summary>
        public double hpeMasked;

        /// <summary>Frames that contributed (position errors and Ground).</summary>
        public long frames;
        /// <summary>Terms of MPJVE (joint-frames with a previous frame).</summary>
        public long velocityTerms;
        /// <summary>Terms of Jitter (joint-frames with three previous frames).</summary>
        public long jitterTerms;
        /// <summary>Contact joint-frames that Skate averaged over.</summary>
        public long skateTerms;
        /// <summary>Masked hand-frames that HPE-masked averaged over.</summary>
        public long maskedHandTerms;
        /// <summary>Frames ignored because a position was not finite.</summary>
        public long skippedFrames;

        public override string ToString() =>
            $"MPJPE {mpjpe:F2} UPE {upe:F2} LPE {lpe:F2} HPE {hpe:F2} RPE {rpe:F2} MPJVE {mpjve:F2} Jitter {jitter:F2} " +
            $"Skate {skate:F3} Ground {ground:F3} (pen {penetration:F3} float {floating:F3}) HPE-masked {hpeMasked:F2}";
    }
}
