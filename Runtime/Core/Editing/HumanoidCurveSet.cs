using System;
using System.Collections.Generic;

namespace EgoMDM.Core
{
    /// <summary>
    /// A humanoid clip's curves sampled per frame (root position and rotation, one value per muscle), as the bake
    /// reads them from the avatar through HumanPoseHandler, and their reduction to keys: per curve the keys
    /// <see cref="KeyframeReducer"/> keeps within the stated error, with linear tangents, so the clip between two
    /// kept keys is the straight line the reducer measured against (the root rotation's four curves share one key
    /// set, reduced in degrees on the normalised interpolation the animation system applies to them).
    /// </summary>
    public sealed class HumanoidCurveSet
    {
        public readonly int FrameCount, MuscleCount;
        public readonly float FrameRate;
        public readonly Vec3[] RootPositions;
        public readonly Quat[] RootRotations;
        /// <summary>Frame-major: frame f's muscles at [f * MuscleCount, (f + 1) * MuscleCount).</summary>
        public readonly float[] Muscles;

        public HumanoidCurveSet(int frameCount, int muscleCount, float frameRate)
        {
            if (frameCount < 0) throw new ArgumentOutOfRangeException(nameof(frameCount));
            if (muscleCount < 0) throw new ArgumentOutOfRangeException(nameof(muscleCount));
            if (!(frameRate > 0f) || float.IsInfinity(frameRate)) throw new ArgumentOutOfRangeException(nameof(frameRate), "the frame rate must be positive and finite");
            FrameCount = frameCount;
            MuscleCount = muscleCount;
            FrameRate = frameRate;
            RootPositions = new Vec3[frameCount];
            RootRotations = new Quat[frameCount];
            Muscles = new float[frameCount * muscleCount];
        }

        public void SetFrame(int frame, Vec3 rootPosition, Quat rootRotation, ReadOnlySpan<float> muscles)
        {
            if ((uint)frame >= (uint)FrameCount) throw new ArgumentOutOfRangeException(nameof(frame));
            if (muscles.Length != MuscleCount) throw new ArgumentException($"{muscles.Length} muscles for {MuscleCount}", nameof(muscles));
            RootPositions[frame] = rootPosition;
            // Neighbouring rotations on one hemisphere, so that component curves interpolate the short way.
            if (frame > 0 && Quat.Dot(RootRotations[frame - 1], rootRotation) < 0f) rootRotation = new Quat(-rootRotation.x, -rootRotation.y, -rootRotation.z, -rootRotation.w);
            RootRotations[frame] = rootRotation;
            muscles.CopyTo(new Span<float>(Muscles, frame * MuscleCount, MuscleCount));
        }

        public float[] MuscleCurve(int muscle)
        {
            var v = new float[FrameCount];
            for (int f = 0; f < FrameCount; f++) v[f] = Muscles[f * MuscleCount + muscle];
            return v;
        }

        /// <summary>
        /// The reduced curves in the order: RootT.x, .y, .z (within <paramref name="positionError"/> m per axis
        /// of the root's path), RootQ.x, .y, .z, .w (within <paramref name="rotationErrorDegrees"/>), then each
        /// muscle (within <paramref name="muscleError"/> muscle units).
        /// </summary>
        public List<CurveKey[]> Reduce(float positionError, float rotationErrorDegrees, float muscleError)
        {
            var curves = new List<CurveKey[]>(7 + MuscleCount);
            int[] rootKeys = KeyframeReducer.Reduce(RootPositions, positionError);
            curves.Add(Keys(Component(RootPositions, 0), rootKeys));
            curves.Add(Keys(Component(RootPositions, 1), rootKeys));
            curves.Add(Keys(Component(RootPositions, 2), rootKeys));
            int[] rotationKeys = KeyframeReducer.Reduce(RootRotations, rotationErrorDegrees, RotationInterpolation.Nlerp);
            for (int c = 0; c < 4; c++) curves.Add(Keys(Component(RootRotations, c), rotationKeys));
            for (int m = 0; m < MuscleCount; m++)
            {
                float[] v = MuscleCurve(m);
                curves.Add(Keys(v, KeyframeReducer.Reduce(v, muscleError)));
            }
            return curves;
        }

        /// <summary>Keys at the kept frames with linear tangents (each segment a straight line).</summary>
        public CurveKey[] Keys(float[] values, int[] kept)
        {
            var keys = new CurveKey[kept.Length];
            for (int i = 0; i < kept.Length; i++)
            {
                float t = kept[i] / FrameRate, v = values[kept[i]];
                float inSlope = i > 0 ? Slope(values, kept[i - 1], kept[i]) : 0f;
                float outSlope = i + 1 < kept.Length ? Slope(values, kept[i], kept[i + 1]) : 0f;
                if (i == 0) inSlope = outSlope;
                if (i == kept.Length - 1) outSlope = inSlope;
                keys[i] = new CurveKey(t, v, inSlope, outSlope);
            }
            return keys;
        }

        float Slope(float[] values, int a, int b) => (values[b] - values[a]) / ((b - a) / FrameRate);

        static float[] Component(Vec3[] v, int c)
        {
            var r = new float[v.Length];
            for (int i = 0; i < v.Length; i++) r[i] = c == 0 ? v[i].x : c == 1 ? v[i].y : v[i].z;
            return r;
        }

        static float[] Component(Quat[] q, int c)
        {
            var r = new float[q.Length];
            for (int i = 0; i < q.Length; i++) r[i] = c == 0 ? q[i].x : c == 1 ? q[i].y : c == 2 ? q[i].z : q[i].w;
            return r;
        }
    }
}
