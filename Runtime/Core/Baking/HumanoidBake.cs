using System;
using System.Threading;

namespace EgoMDM.Core
{
    /// <summary>
    /// Bakes a replay's poses onto a humanoid avatar (the data of an animation clip) with the same retargeting
    /// the live avatar uses, and picks the keys to keep per curve within stated errors.
    /// </summary>
    public static class HumanoidBake
    {
        /// <summary>
        /// Retargets every pose (<paramref name="user"/> is the body the poses were decoded on, the replay's
        /// <see cref="SessionReplay.Shape"/>). Progress per frame, cancellation throws OperationCanceledException.
        /// </summary>
        public static HumanoidClip Bake(in HumanoidRetarget retarget, in BodyShape user, RetargetMode mode,
            ReadOnlySpan<BodyPose> poses, float frameRate, CancellationToken cancel = default, Action<float> progress = null)
        {
            if (!(frameRate > 0f) || float.IsInfinity(frameRate))
                throw new ArgumentOutOfRangeException(nameof(frameRate), frameRate, "a frame rate is a positive number of frames per second");
            int n = poses.Length, J = Skeleton.JointCount;
            var clip = new HumanoidClip
            {
                FrameCount = n,
                FrameRate = frameRate,
                BoneRotations = new Quat[n * J],
                HipsPositions = new Vec3[n],
                AvatarScales = new float[n],
            };
            for (int j = 0; j < J; j++) clip.HasBone[j] = retarget.Has(j);
            var report = new BakeProgress(cancel, progress);
            cancel.ThrowIfCancellationRequested();
            for (int f = 0; f < n; f++)
            {
                report.At(f, n);
                retarget.Apply(poses[f], user, mode, clip.BoneRotations.AsSpan(f * J, J), out clip.HipsPositions[f], out clip.AvatarScales[f]);
            }
            report.At(n, n);
            return clip;
        }

        /// <summary>
        /// The keys to keep per curve (<see cref="KeyframeReducer"/>): hips within <paramref name="positionError"/>
        /// metres, bones within <paramref name="rotationErrorDegrees"/>, rebuilt with <paramref name="interpolation"/>.
        /// </summary>
        public static HumanoidClipKeys ReduceKeys(HumanoidClip clip, float positionError, float rotationErrorDegrees,
            RotationInterpolation interpolation = RotationInterpolation.Slerp)
        {
            if (clip == null) throw new ArgumentNullException(nameof(clip));
            var keys = new HumanoidClipKeys { Bones = new int[Skeleton.JointCount][] };
            keys.Hips = KeyframeReducer.Reduce(clip.HipsPositions, positionError);
            keys.KeptKeys = keys.Hips.Length;
            keys.OriginalKeys = clip.FrameCount;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                if (!clip.HasBone[j]) { keys.Bones[j] = Array.Empty<int>(); continue; }
                keys.Bones[j] = KeyframeReducer.Reduce(clip.BoneCurve(j), rotationErrorDegrees, interpolation);
                keys.KeptKeys += keys.Bones[j].Length;
                keys.OriginalKeys += clip.FrameCount;
            }
            return keys;
        }
    }
}
