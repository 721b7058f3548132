using System;
using System.Collections.Generic;
using System.IO;
using System.Threading;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// Bakes a replayed range to a humanoid AnimationClip (the avatar posed per frame, read back as muscles through
    /// HumanPoseHandler, curves reduced within <see cref="BakeSettings"/>: the clip plays on any humanoid through
    /// Mecanim's retargeting) or to BVH (<see cref="BvhBake"/>: the file is replaced whole or not at all). Both
    /// report progress and stop when it returns false; a cancelled or failed bake writes nothing.
    /// </summary>
    public static class ReplayBaker
    {
        /// <summary>Reports what is done (0..1); false cancels.</summary>
        public delegate bool Progress(string what, float progress);

        internal static bool TryBakeClip(ReplaySession s, FrameRange range, BakeSettings settings, string assetPath, Progress progress,
            out AnimationClip clip, out string error)
        {
            clip = null;
            try
            {
                if (!TrySample(s, range, progress, out HumanoidCurveSet set, out error)) return false;
                clip = BuildClip(set, settings);
                AssetDatabase.CreateAsset(clip, assetPath);
                return true;
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
        }

        /// <summary>Poses the avatar at every frame of the range and reads its muscles.</summary>
        internal static bool TrySample(ReplaySession s, FrameRange range, Progress progress, out HumanoidCurveSet set, out string error)
        {
            set = null;
            Animator animator = s.Avatar;
            if (animator == null || animator.avatar == null || !animator.avatar.isHuman)
            {
                error = "the avatar is not a humanoid: a clip of muscles needs a humanoid Avatar (bake BVH instead).";
                return false;
            }
            SessionReplay replay = s.Model.Replay;
            if (range.Count <= 0 || range.End > replay.FrameCount) { error = $"frames {range} are not in the session"; return false; }
            var handler = new HumanPoseHandler(animator.avatar, animator.transform);
            var pose = new HumanPose { muscles = new float[HumanTrait.MuscleCount] };
            set = new HumanoidCurveSet(range.Count, HumanTrait.MuscleCount, (float)replay.FrameRate);
            for (int i = 0; i < range.Count; i++)
            {
                if (i % BakeProgress.Interval == 0 && progress != null && !progress($"frame {i} of {range.Count}", i / (float)range.Count))
                {
                    set = null;
                    error = "the bake was cancelled; nothing was written.";
                    return false;
                }
                s.Driver.Apply(replay.PoseAt(range.Start + i), replay.Shape, null);
                handler.GetHumanPose(ref pose);
                Vector3 p = pose.bodyPosition;
                Quaternion q = pose.bodyRotation;
                set.SetFrame(i, new Vec3(p.x, p.y, p.z), new Quat(q.x, q.y, q.z, q.w), pose.muscles);
            }
            error = null;
            return true;
        }

        /// <summary>The clip of the sampled curves, reduced within the settings.</summary>
        public static AnimationClip BuildClip(HumanoidCurveSet set, BakeSettings settings)
        {
            List<CurveKey[]> curves = set.Reduce(settings.positionError, settings.rotationErrorDegrees, settings.muscleError);
            var clip = new AnimationClip { frameRate = set.FrameRate };
            string[] muscles = HumanTrait.MuscleName;
            for (int c = 0; c < curves.Count; c++)
            {
                string property = c < 3 ? HumanoidCurveNames.RootPosition[c]
                    : c < 7 ? HumanoidCurveNames.RootRotation[c - 3]
                    : HumanoidCurveNames.OfMuscle(muscles[c - 7]);
                CurveKey[] keys = curves[c];
                var frames = new Keyframe[keys.Length];
                for (int k = 0; k < keys.Length; k++) frames[k] = new Keyframe(keys[k].Time, keys[k].Value, keys[k].InTangent, keys[k].OutTangent);
                AnimationUtility.SetEditorCurve(clip, EditorCurveBinding.FloatCurve("", typeof(Animator), property), new AnimationCurve(frames));
            }
            return clip;
        }

        internal static bool TryBakeBvh(ReplaySession s, FrameRange range, string path, Progress progress, out string error)
        {
            SessionReplay replay = s.Model.Replay;
            try
            {
                if (range.Count <= 0 || range.End > replay.FrameCount) { error = $"frames {range} are not in the session"; return false; }
                // Computing the frames is the slow half (the networks run); writing the text is the rest.
                for (int f = range.Start; f < range.End; f++)
                {
                    if ((f - range.Start) % BakeProgress.Interval == 0 && progress != null &&
                        !progress($"computing frame {f - range.Start} of {range.Count}", 0.8f * (f - range.Start) / range.Count))
                    {
                        error = "the bake was cancelled; nothing was written.";
                        return false;
                    }
                    replay.PoseAt(f);
                }
                BodyPose[] poses = replay.Poses(range);
                // Cancelling throws from the report, so that even the last report (after the last frame line, before
                // the file is committed) leaves the old file: BvhBake's AtomicFile is then dropped uncommitted.
                BvhBake.WriteFile(path, replay.Shape, poses, (float)replay.FrameRate, CancellationToken.None, p =>
                {
                    if (progress != null && !progress("writing", 0.8f + 0.2f * p)) throw new OperationCanceledException();
                });
                error = null;
                return true;
            }
            catch (OperationCanceledException) { error = "the bake was cancelled; nothing was written (an existing file is as it was)."; return false; }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException || e is ArgumentException)
            {
                error = $"cannot write {path}: {e.Message} (an existing file is as it was).";
                return false;
            }
            finally
            {
                EditorUtility.ClearProgressBar();
            }
        }
    }
}
