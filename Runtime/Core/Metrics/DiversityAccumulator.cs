using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The seed's Diversity (cm): for S samples generated from the same input (different initial noise), the mean
    /// over sample pairs i &lt; j of the mean over lower-body joints (body-model.md) and frames of 100 |p_i - p_j|;
    /// the reported figure is the mean over inputs. Streams frame by frame; every pair has the same number of
    /// terms, so one running mean over (pair, joint, frame) equals the mean of the pairs' means.
    /// Frames with fewer than two samples or a non-finite position are skipped.
    /// </summary>
    public sealed class DiversityAccumulator
    {
        double _inputSum, _inputTerms;
        double _totalOfInputs;
        int _inputs;

        /// <summary>
        /// One frame of the current input: <paramref name="samples"/> holds <paramref name="sampleCount"/> poses of
        /// 22 global joint positions each, one after another.
        /// </summary>
        public void AddFrame(ReadOnlySpan<Vec3> samples, int sampleCount)
        {
            int joints = Skeleton.JointCount;
            if (sampleCount < 2 || samples.Length < sampleCount * joints) return;
            for (int i = 0; i < sampleCount * joints; i++) if (!samples[i].IsFinite) return;
            ReadOnlySpan<int> lower = Skeleton.LowerBody;
            for (int a = 0; a < sampleCount; a++)
                for (int b = a + 1; b < sampleCount; b++)
                    for (int k = 0; k < lower.Length; k++)
                    {
                        Vec3 pa = samples[a * joints + lower[k]], pb = samples[b * joints + lower[k]];
                        double dx = (double)pa.x - pb.x, dy = (double)pa.y - pb.y, dz = (double)pa.z - pb.z;
                        _inputSum += 100.0 * System.Math.Sqrt(dx * dx + dy * dy + dz * dz);
                        _inputTerms++;
                    }
        }

        /// <summary>Closes the current input (its frames all added); an input with no terms is not counted.</summary>
        public void EndInput()
        {
            if (_inputTerms > 0) { _totalOfInputs += _inputSum / _inputTerms; _inputs++; }
            _inputSum = 0; _inputTerms = 0;
        }

        public int Inputs => _inputs;

        /// <summary>Mean over closed inputs (cm); 0 when none.</summary>
        public double Result => _inputs > 0 ? _totalOfInputs / _inputs : 0.0;

        public void Clear() { _inputSum = _inputTerms = _totalOfInputs = 0; _inputs = 0; }
    }
}
