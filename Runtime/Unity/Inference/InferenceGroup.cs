using System;
using EgoMDM.Core;
using UnityEngine;
#if EGOMDM_INFERENCE_ENGINE
using Unity.InferenceEngine;
#else
using Unity.Sentis;
#endif

namespace EgoMDM
{
    /// <summary>
    /// The avatars of a scene that share one model (the same encoder, denoiser and manifest assets on the same
    /// device): one <see cref="SentisMotionModel"/> and one <see cref="BodyTrackerBatch"/> whose slots are the
    /// avatars' trackers, so a frame runs one batched recurrent step and K batched denoiser calls for all of them
    /// (<see cref="PoseDecodeScheduler"/> calls <see cref="RunFrame"/>). Made by the first avatar that joins,
    /// disposed when the last leaves. Main thread only.
    /// </summary>
    internal sealed class InferenceGroup : IDisposable
    {
        /// <summary>Rows of one inference call; more avatars than this run in several calls per stage.</summary>
        public const int BatchCapacity = 64;

        readonly ModelAsset m_Encoder, m_Denoiser;
        readonly TextAsset m_Manifest;
        readonly InferenceDevice m_Device;
        readonly SentisMotionModel m_Model;
        readonly BodyTrackerBatch m_Batch;
        EgoMDMBody[] m_Bodies = new EgoMDMBody[4];
        double[] m_Times = new double[4];

        InferenceGroup(ModelAsset encoder, ModelAsset denoiser, TextAsset manifest, InferenceDevice device,
            SentisMotionModel model, BodyTrackerBatch batch)
        {
            m_Encoder = encoder;
            m_Denoiser = denoiser;
            m_Manifest = manifest;
            m_Device = device;
            m_Model = model;
            m_Batch = batch;
        }

        public int Count => m_Batch.Count;

        /// <summary>Loads the model and makes the batch; false with one sentence in <paramref name="error"/>
        /// (<see cref="SentisMotionModel.TryCreate(ModelAsset, ModelAsset, MotionTensorLayout, InferenceDevice, int, out SentisMotionModel, out string)"/>'s
        /// refusals, or a model that does not fit the pipeline), nothing left allocated.</summary>
        public static bool TryCreate(ModelAsset encoder, ModelAsset denoiser, TextAsset manifest, ModelDescription description,
            InferenceDevice device, out InferenceGroup group, out string error)
        {
            group = null;
            if (!SentisMotionModel.TryCreate(encoder, denoiser, description.layout, device, BatchCapacity, out SentisMotionModel model, out error))
                return false;
            try
            {
                var batch = new BodyTrackerBatch(model, description.info, 4);
                group = new InferenceGroup(encoder, denoiser, manifest, device, model, batch);
                return true;
            }
            catch (ArgumentException e)
            {
                model.Dispose();
                error = $"the model does not fit the pipeline ({e.Message}).";
                return false;
            }
        }

        public bool Serves(ModelAsset encoder, ModelAsset denoiser, TextAsset manifest, InferenceDevice device) =>
            m_Encoder == encoder && m_Denoiser == denoiser && m_Manifest == manifest && m_Device == device;

        /// <summary>A fresh tracker for <paramref name="body"/> in a free slot (ArgumentException: settings refused).</summary>
        public BodyTracker Join(EgoMDMBody body, in BodyTrackerSettings settings, out int slot)
        {
            slot = m_Batch.Join(settings);
            if (slot >= m_Bodies.Length)
            {
                Array.Resize(ref m_Bodies, m_Batch.Capacity);
                Array.Resize(ref m_Times, m_Batch.Capacity);
            }
            m_Bodies[slot] = body;
            return m_Batch[slot];
        }

        public void Leave(int slot)
        {
            if (!m_Batch.Leave(slot)) return;
            m_Bodies[slot] = null;
        }

        /// <summary>Runs the ticks due for every automatically updated avatar at the time its devices were read this
        /// frame, in one batch; the others (manual update, not ready) run nothing.</summary>
        public void RunFrame()
        {
            for (int s = 0; s < m_Times.Length; s++)
            {
                EgoMDMBody body = m_Bodies[s];
                m_Times[s] = body != null && body.isReady && !body.manualUpdate ? body.frameTime : double.NaN;
            }
            try
            {
                m_Batch.Update(m_Times);
            }
            catch (Exception e)
            {
                // Every avatar of the batch shares the failing model: each says so once and disables itself (which
                // takes it out of the batch), rather than an exception every frame.
                for (int s = 0; s < m_Bodies.Length; s++)
                    if (m_Bodies[s] != null && !double.IsNaN(m_Times[s])) m_Bodies[s].FailModel(e);
            }
        }

        public void Dispose() => m_Model.Dispose();
    }
}
