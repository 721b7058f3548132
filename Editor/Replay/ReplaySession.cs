using System;
using System.Collections.Generic;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// One session opened in the replay window: the read session, the avatar's replay on the body's own model
    /// (Sentis, on the CPU) and settings, an optional comparison replay (another preset, or another body's model
    /// and settings), the window's state (<see cref="ReplayWindowModel"/>) and the avatar it poses. The avatar's
    /// transforms are put back as they were when the session is closed. <see cref="Active"/> is what the body's
    /// inspector draws ghosts for and sends IK changes to.
    /// </summary>
    internal sealed class ReplaySession : IDisposable
    {
        public static ReplaySession Active { get; private set; }

        readonly List<IDisposable> m_Owned = new List<IDisposable>();
        readonly List<(Transform t, Vector3 p, Quaternion r, Vector3 s)> m_SavedPose = new List<(Transform, Vector3, Quaternion, Vector3)>();
        Animator m_BuiltMannequin;
        HumanoidDriver m_Driver;

        public EgoMDMBody Body { get; private set; }
        /// <summary>The body whose model and settings the comparison runs, or null (a preset, or no comparison).</summary>
        public EgoMDMBody ComparisonBody { get; private set; }
        public SessionReadResult Read { get; private set; }
        public string Path { get; private set; }
        public string DamageWarning { get; private set; }
        public ReplayWindowModel Model { get; private set; }
        public Animator Avatar => m_Driver?.animator;
        public HumanoidDriver Driver => m_Driver;

        /// <summary>
        /// Reads the session and builds both replays and the avatar. False with one message (nothing is changed:
        /// no file written, the scene as it was) for a file that cannot be read, a newer version, no head samples,
        /// a body without a model or a model that does not fit.
        /// </summary>
        public static bool TryOpen(string path, EgoMDMBody body, EgoMDMBody comparisonBody, string comparisonPreset,
            out ReplaySession session, out string error)
        {
            session = null;
            // One session at a time: the previous one puts its avatar back before this one saves the avatar's pose.
            Active?.Dispose();
            if (body == null) { error = "choose an EgoMDM Body in the scene: its model, settings and avatar replay the session."; return false; }
            if (!SessionLoad.TryRead(path, out SessionReadResult read, out error)) return false;
            var s = new ReplaySession { Body = body, Read = read, Path = path, DamageWarning = SessionLoad.DamageWarning(read) };
            try
            {
                if (!s.TryReplay(body, body.settings.ik, out SessionReplay main, out error)) { s.Dispose(); return false; }
                SessionReplay comparison = null;
                if (comparisonBody != null)
                {
                    s.ComparisonBody = comparisonBody;
                    if (!s.TryReplay(comparisonBody, comparisonBody.settings.ik, out comparison, out error)) { error = "the comparison: " + error; s.Dispose(); return false; }
                }
                else if (!string.IsNullOrEmpty(comparisonPreset))
                {
                    if (!IkPresets.TryGet(comparisonPreset, out IkSettings ik)) { error = $"no IK preset '{comparisonPreset}'"; s.Dispose(); return false; }
                    if (!s.TryReplay(body, ik, out comparison, out error)) { s.Dispose(); return false; }
                }
                if (!s.TryBindAvatar(main.Shape, out error)) { s.Dispose(); return false; }
                s.Model = new ReplayWindowModel(main, comparison);
            }
            catch (Exception e) when (e is SessionReplayException || e is ArgumentException || e is InvalidOperationException)
            {
                error = e.Message;
                s.Dispose();
                return false;
            }
            Active = s;
            session = s;
            return true;
        }

        bool TryReplay(EgoMDMBody source, in IkSettings ik, out SessionReplay replay, out string error)
        {
            replay = null;
            if (!ModelDescription.TryRead(source.modelManifest, out ModelDescription description, out error)) return false;
            if (!SentisMotionModel.TryCreate(source.encoderModel, source.denoiserModel, description.layout, InferenceDevice.Cpu,
                    out SentisMotionModel model, out error)) return false;
            m_Owned.Add(model);
            BodyTracker tracker;
            try
            {
                BodyTrackerSettings ts = source.settings.ToTrackerSettings();
                ts.ik = ik;
                tracker = new BodyTracker(model, model, description.info, ts);
            }
            catch (ArgumentException e)
            {
                error = $"the model does not fit the pipeline ({e.Message}).";
                return false;
            }
            ulong seed = unchecked((ulong)(uint)source.settings.noiseSeed);
            return SessionReplay.TryCreate(Read.Session, tracker, seed, out replay, out error);
        }

        bool TryBindAvatar(in BodyShape shape, out string error)
        {
            Animator target = Body.animator;
            if (target == null)
            {
                m_BuiltMannequin = Mannequin.Build(Body.transform, shape);
                target = m_BuiltMannequin;
                if (target == null) { error = "the body has no Animator and no mannequin could be built."; return false; }
            }
            else
            {
                foreach (Transform t in target.GetComponentsInChildren<Transform>())
                    m_SavedPose.Add((t, t.localPosition, t.localRotation, t.localScale));
            }
            if (!HumanoidDriver.TryCreate(target, out m_Driver, out string driverError))
            {
                error = "the avatar cannot be driven: " + driverError;
                return false;
            }
            m_Driver.mode = Body.settings.retargetMode;
            error = null;
            return true;
        }

        /// <summary>Writes the avatar's shown frame.</summary>
        public void ApplyPose()
        {
            if (m_Driver == null || Model == null || Model.ShownFrame < 0) return;
            m_Driver.Apply(Model.Replay.CurrentPose, Model.Replay.Shape, Body.trackingSpace);
        }

        /// <summary>A body's IK changed in the inspector: the avatar's or the comparison's replay takes it (the frames
        /// are computed again).</summary>
        public static void SettingsChanged(EgoMDMBody body)
        {
            ReplaySession s = Active;
            if (s == null || s.Model == null || body == null) return;
            if (s.Body == body) s.Model.SetIk(body.settings.ik);
            if (s.ComparisonBody == body) s.Model.SetComparisonIk(body.settings.ik);
        }

        /// <summary>Where a point of the session's tracking space is in the scene (the body's tracking space).</summary>
        public Vector3 ToWorld(Vec3 p)
        {
            Transform space = Body != null ? Body.trackingSpace : null;
            return space != null ? space.TransformPoint(p.ToVector3()) : p.ToVector3();
        }

        public void Dispose()
        {
            m_Driver?.Dispose();
            m_Driver = null;
            foreach ((Transform t, Vector3 p, Quaternion r, Vector3 sc) in m_SavedPose)
            {
                if (t == null) continue;
                t.localPosition = p;
                t.localRotation = r;
                t.localScale = sc;
            }
            m_SavedPose.Clear();
            if (m_BuiltMannequin != null) UnityEngine.Object.DestroyImmediate(m_BuiltMannequin.gameObject);
            m_BuiltMannequin = null;
            foreach (IDisposable d in m_Owned) d.Dispose();
            m_Owned.Clear();
            if (Active == this) Active = null;
            SceneView.RepaintAll();
        }
    }
}
