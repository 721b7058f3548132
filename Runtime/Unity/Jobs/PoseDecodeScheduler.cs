using System;
using System.Collections.Generic;
using EgoMDM.Core;
using Unity.Collections;
using Unity.Jobs;
using UnityEngine;
#if EGOMDM_INFERENCE_ENGINE
using Unity.InferenceEngine;
#else
using Unity.Sentis;
#endif

namespace EgoMDM
{
    /// <summary>
    /// The scene-wide half of a frame: after every avatar has read its devices (in its Update), the first avatar's
    /// LateUpdate runs the inference of all avatars that share a model as one batch (<see cref="InferenceGroup"/>:
    /// one recurrent step and K denoiser calls for all of them), then collects every enabled avatar's pending
    /// decode requests into one persistent NativeArray, schedules one <see cref="DecodePosesJob"/> over all of
    /// them, completes it (the frame's only sync point) and hands each avatar its poses to write. Arrays grow when
    /// avatars join, never per frame. Main thread only.
    /// </summary>
    public static class PoseDecodeScheduler
    {
        /// <summary>Requests one tracker can leave per update (its last two ticks).</summary>
        public const int RequestsPerAvatar = 2;
        const int InnerLoopBatch = 1;

        static readonly List<EgoMDMBody> s_Bodies = new List<EgoMDMBody>();
        static readonly List<InferenceGroup> s_Groups = new List<InferenceGroup>();
        static readonly List<int> s_Counts = new List<int>();
        static NativeArray<DecodeRequest> s_Requests;
        static NativeArray<BodyPose> s_Poses;
        static int s_LastFrame = int.MinValue;
        // While the poses are handed out, an avatar's listener may disable, enable or Evaluate avatars: the lists and
        // the arrays the poses are read from must not move under the loop, so leaving marks the entry and the list
        // is compacted after it.
        static bool s_Applying, s_LeftWhileApplying;

        /// <summary>Avatars taking part.</summary>
        public static int Count => s_Bodies.Count;

        /// <summary>
        /// Gives <paramref name="body"/> a tracker in the batch of the avatars that use the same model assets and
        /// device (made, and the model loaded, for the first of them) and registers it for the decode job. False
        /// with one sentence in <paramref name="error"/> (the model's refusals), nothing registered.
        /// </summary>
        internal static bool Join(EgoMDMBody body, ModelAsset encoder, ModelAsset denoiser, TextAsset manifest, ModelDescription description,
            InferenceDevice device, in BodyTrackerSettings settings, out BodyTracker tracker, out string error)
        {
            tracker = null;
            InferenceGroup group = s_Groups.Find(g => g.Serves(encoder, denoiser, manifest, device));
            bool made = false;
            if (group == null)
            {
                if (!InferenceGroup.TryCreate(encoder, denoiser, manifest, description, device, out group, out error)) return false;
                s_Groups.Add(group);
                made = true;
            }
            try
            {
                tracker = group.Join(body, settings, out int slot);
                body.inferenceSlot = (group, slot);
            }
            catch (ArgumentException e)
            {
                if (made) { s_Groups.Remove(group); group.Dispose(); }
                error = $"the model does not fit the pipeline ({e.Message}).";
                return false;
            }
            Register(body);
            error = null;
            return true;
        }

        /// <summary>Takes <paramref name="body"/> out of its batch (the others keep their state) and of the decode
        /// job; the last avatar of a model releases it.</summary>
        internal static void Leave(EgoMDMBody body)
        {
            Unregister(body);
            (InferenceGroup group, int slot) = body.inferenceSlot;
            body.inferenceSlot = (null, -1);
            if (group == null) return;
            group.Leave(slot);
            if (group.Count > 0) return;
            s_Groups.Remove(group);
            group.Dispose();
        }

        internal static void Register(EgoMDMBody body)
        {
            if (s_Bodies.Contains(body)) return;
            s_Bodies.Add(body);
            s_Counts.Add(0);
            EnsureCapacity(s_Bodies.Count * RequestsPerAvatar);
        }

        internal static void Unregister(EgoMDMBody body)
        {
            int at = s_Bodies.IndexOf(body);
            if (at < 0) return;
            if (s_Applying)
            {
                s_Bodies[at] = null;
                s_LeftWhileApplying = true;
                return;
            }
            s_Bodies.RemoveAt(at);
            s_Counts.RemoveAt(at);
            if (s_Bodies.Count == 0) DisposeArrays();
        }

        static void EnsureCapacity(int n)
        {
            // A join from a listener while the poses are read: the next frame's Run grows the arrays.
            if (s_Applying || (s_Requests.IsCreated && s_Requests.Length >= n)) return;
            DisposeArrays();
            s_Requests = new NativeArray<DecodeRequest>(n, Allocator.Persistent, NativeArrayOptions.UninitializedMemory);
            s_Poses = new NativeArray<BodyPose>(n, Allocator.Persistent, NativeArrayOptions.UninitializedMemory);
        }

        static void DisposeArrays()
        {
            if (s_Requests.IsCreated) s_Requests.Dispose();
            if (s_Poses.IsCreated) s_Poses.Dispose();
            // Frame numbers restart with play mode (also without a domain reload).
            s_LastFrame = int.MinValue;
        }

        /// <summary>Runs the inference of every automatically updated avatar (one batch per model), then decodes and
        /// writes them; once per frame however often it is called.</summary>
        internal static void RunFrame(int frame)
        {
            if (frame == s_LastFrame) return;
            s_LastFrame = frame;
            // From the last: a batch whose model fails disables its avatars, and the last of them removes the group.
            for (int i = s_Groups.Count - 1; i >= 0; i--)
                if (i < s_Groups.Count) s_Groups[i].RunFrame();
            Run(null);
        }

        /// <summary>Decodes and writes one avatar now (<see cref="EgoMDMBody.Evaluate"/>), with the same job.</summary>
        internal static void RunOne(EgoMDMBody body) => Run(body);

        static void Run(EgoMDMBody only)
        {
            if (s_Applying)
            {
                // Evaluate from a listener of this frame's poses: the arrays hold the others' poses, so this one
                // decodes on the main thread.
                if (only != null) only.ApplyPoses(ReadOnlySpan<BodyPose>.Empty);
                return;
            }
            if (s_Bodies.Count == 0) return;
            EnsureCapacity(s_Bodies.Count * RequestsPerAvatar);
            Span<DecodeRequest> requests = s_Requests.AsSpan();
            int n = 0;
            for (int i = 0; i < s_Bodies.Count; i++)
            {
                EgoMDMBody body = s_Bodies[i];
                int count = Takes(body, only) ? body.CollectRequests(requests.Slice(n, RequestsPerAvatar)) : 0;
                s_Counts[i] = count;
                n += count;
            }
            if (n > 0)
            {
                var job = new DecodePosesJob { requests = s_Requests, poses = s_Poses };
                JobHandle handle = job.Schedule(n, InnerLoopBatch);
                JobHandle.ScheduleBatchedJobs();
                handle.Complete();
            }
            ReadOnlySpan<BodyPose> poses = s_Poses.AsReadOnlySpan();
            int at = 0, bodies = s_Bodies.Count;
            s_Applying = true;
            try
            {
                for (int i = 0; i < bodies; i++)
                {
                    int count = s_Counts[i];
                    EgoMDMBody body = s_Bodies[i];
                    if (body != null && Takes(body, only))
                    {
                        // An avatar that cannot be written (its bones destroyed) would throw every frame and keep the
                        // avatars after it from being written: it says so once and disables itself.
                        try { body.ApplyPoses(poses.Slice(at, count)); }
                        catch (Exception e)
                        {
                            Debug.LogError($"EgoMDM Body '{body.name}': writing the avatar failed ({e.GetType().Name}: {e.Message}). The component disables itself.", body);
                            body.enabled = false;
                        }
                    }
                    at += count;
                }
            }
            finally
            {
                s_Applying = false;
                if (s_LeftWhileApplying) Compact();
            }
        }

        static void Compact()
        {
            s_LeftWhileApplying = false;
            for (int i = s_Bodies.Count - 1; i >= 0; i--)
            {
                if (s_Bodies[i] != null) continue;
                s_Bodies.RemoveAt(i);
                s_Counts.RemoveAt(i);
            }
            if (s_Bodies.Count == 0) DisposeArrays();
        }

        static bool Takes(EgoMDMBody body, EgoMDMBody only) =>
            body != null && (only != null ? body == only : !body.manualUpdate);
    }
}
