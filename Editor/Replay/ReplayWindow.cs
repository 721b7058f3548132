using System;
using System.Globalization;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// Window > EgoMDM > Replay: opens a session in edit mode and replays it through an EgoMDM Body's model and
    /// settings onto its avatar: a timeline with scrubbing, play, pause, speed and frame steps; the recorded
    /// body and a second setting or model as ghosts (drawn in the Scene view while the body is selected); the
    /// metrics over a marked range; simulated tracking loss; bakes to an AnimationClip or BVH. Everything it shows
    /// comes from <see cref="ReplayWindowModel"/>; a session that cannot be opened says why here and nothing changes.
    /// </summary>
    public sealed class ReplayWindow : EditorWindow
    {
        static readonly string[] SpeedNames = { "0.25x", "0.5x", "1x", "2x", "4x" };
        static readonly double[] Speeds = { 0.25, 0.5, 1.0, 2.0, 4.0 };

        [SerializeField] EgoSessionAsset m_Session;
        [SerializeField] EgoMDMBody m_Body;
        [SerializeField] EgoMDMBody m_ComparisonBody;
        [SerializeField] int m_ComparisonPreset;
        [SerializeField] float m_PositionError = BakeSettings.DefaultPositionError;
        [SerializeField] float m_RotationError = BakeSettings.DefaultRotationErrorDegrees;
        [SerializeField] float m_MuscleError = BakeSettings.DefaultMuscleError;

        string m_Message;
        MessageType m_MessageType;
        double m_LastUpdate;
        string m_MetricsText;

        ReplaySession Session => ReplaySession.Active;

        [MenuItem("Window/EgoMDM/Replay")]
        public static ReplayWindow Open() => GetWindow<ReplayWindow>("EgoMDM Replay");

        /// <summary>Opens the window on a session asset (the session's inspector button).</summary>
        public static void Open(EgoSessionAsset asset)
        {
            ReplayWindow w = Open();
            w.m_Session = asset;
            w.TryOpenSession();
        }

        void OnEnable()
        {
            EditorApplication.update += OnEditorUpdate;
            m_LastUpdate = EditorApplication.timeSinceStartup;
        }

        void OnDisable()
        {
            EditorApplication.update -= OnEditorUpdate;
            Session?.Dispose();
        }

        void OnEditorUpdate()
        {
            double now = EditorApplication.timeSinceStartup;
            double dt = now - m_LastUpdate;
            m_LastUpdate = now;
            ReplaySession s = Session;
            if (s == null || s.Model == null) return;
            try
            {
                if (s.Model.Update(dt))
                {
                    s.ApplyPose();
                    SceneView.RepaintAll();
                    Repaint();
                }
                else if (s.Model.IsCatchingUp) Repaint();
            }
            catch (Exception e) when (e is SessionReplayException || e is ArgumentException || e is InvalidOperationException)
            {
                Fail("the replay stopped: " + e.Message);
            }
        }

        void Fail(string message)
        {
            m_Message = message;
            m_MessageType = MessageType.Error;
            Session?.Dispose();
            Repaint();
        }

        internal bool TryOpenSession()
        {
            m_MetricsText = null;
            Session?.Dispose();
            if (m_Session == null) { m_Message = "choose a session asset (.egosession)."; m_MessageType = MessageType.Info; return false; }
            if (!m_Session.isReadable) { m_Message = "not a readable session: " + m_Session.error; m_MessageType = MessageType.Error; return false; }
            if (m_Body == null) m_Body = UnityEngine.Object.FindFirstObjectByType<EgoMDMBody>();
            string path = AssetDatabase.GetAssetPath(m_Session);
            string preset = m_ComparisonPreset > 0 ? IkPresets.Names[m_ComparisonPreset - 1] : null;
            if (!ReplaySession.TryOpen(path, m_Body, m_ComparisonBody, preset, out ReplaySession s, out string error))
            {
                m_Message = error;
                m_MessageType = MessageType.Error;
                return false;
            }
            m_Message = s.DamageWarning;
            m_MessageType = MessageType.Warning;
            return true;
        }

        void OnGUI()
        {
            m_Session = (EgoSessionAsset)EditorGUILayout.ObjectField("Session", m_Session, typeof(EgoSessionAsset), false);
            m_Body = (EgoMDMBody)EditorGUILayout.ObjectField("Body", m_Body, typeof(EgoMDMBody), true);
            m_ComparisonBody = (EgoMDMBody)EditorGUILayout.ObjectField("Compare with body", m_ComparisonBody, typeof(EgoMDMBody), true);
            string[] presets = new string[IkPresets.Names.Length + 1];
            presets[0] = "None";
            Array.Copy(IkPresets.Names, 0, presets, 1, IkPresets.Names.Length);
            m_ComparisonPreset = EditorGUILayout.Popup("Compare with preset", m_ComparisonPreset, presets);
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Open")) TryOpenSession();
            if (Session != null && GUILayout.Button("Close")) { Session.Dispose(); m_Message = null; }
            EditorGUILayout.EndHorizontal();
            if (!string.IsNullOrEmpty(m_Message)) EditorGUILayout.HelpBox(m_Message, m_MessageType);

            ReplaySession s = Session;
            if (s == null || s.Model == null) return;
            ReplayWindowModel m = s.Model;
            if (m.FrameCount == 0) { EditorGUILayout.HelpBox("the session has no frames to replay.", MessageType.Warning); return; }

            EditorGUILayout.Space();
            int frame = EditorGUILayout.IntSlider("Frame", m.TargetFrame, 0, m.FrameCount - 1);
            if (frame != m.TargetFrame) m.SetFrame(frame);
            EditorGUILayout.LabelField("Time", string.Format(CultureInfo.InvariantCulture, "{0:0.000} s of {1:0.000} s", m.Timeline.Time, m.Timeline.Duration));
            DrawLossRow("Left controller", m, Device.LeftController);
            DrawLossRow("Right controller", m, Device.RightController);
            if (m.IsCatchingUp)
                EditorGUILayout.LabelField("Computing", string.Format(CultureInfo.InvariantCulture, "{0:0%} of the frames up to {1}", m.CatchUpProgress, m.TargetFrame));

            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("|<")) m.SetFrame(0);
            if (GUILayout.Button("<")) m.StepFrames(-1);
            if (GUILayout.Button(m.Timeline.IsPlaying ? "Pause" : "Play")) m.TogglePlay();
            if (GUILayout.Button(">")) m.StepFrames(1);
            if (GUILayout.Button(">|")) m.SetFrame(m.FrameCount - 1);
            EditorGUILayout.EndHorizontal();
            int speed = Array.IndexOf(Speeds, m.Timeline.Speed);
            int chosen = EditorGUILayout.Popup("Speed", speed < 0 ? 2 : speed, SpeedNames);
            if (chosen != speed) m.Timeline.Speed = Speeds[chosen];
            m.Timeline.Loop = EditorGUILayout.Toggle("Loop", m.Timeline.Loop);

            EditorGUILayout.Space();
            FrameRange range = m.PlayedRange;
            EditorGUILayout.LabelField("Range", m.HasMarkedRange ? $"frames {range.Start} to {range.End - 1}" : "the whole session");
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Mark in")) m.MarkIn(m.TargetFrame);
            if (GUILayout.Button("Mark out")) m.MarkOut(m.TargetFrame);
            if (GUILayout.Button("Whole session")) m.ClearRange();
            EditorGUILayout.EndHorizontal();
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Left off over range")) m.SimulateLossOverPlayedRange(Device.LeftController);
            if (GUILayout.Button("Right off over range")) m.SimulateLossOverPlayedRange(Device.RightController);
            if (GUILayout.Button("Clear simulated loss")) m.ClearSimulatedLoss();
            EditorGUILayout.EndHorizontal();

            EditorGUILayout.Space();
            if (m.HasGroundTruth) m.ShowGroundTruth = EditorGUILayout.Toggle("Ghost: recorded body", m.ShowGroundTruth);
            else EditorGUILayout.LabelField("Ghost: recorded body", "none in this session");
            if (m.Comparison != null) m.ShowComparison = EditorGUILayout.Toggle("Ghost: comparison", m.ShowComparison);
            EditorGUILayout.LabelField("Ghosts and devices are drawn in the Scene view while the body is selected.");
            if (GUILayout.Button("Metrics over the range")) m_MetricsText = MetricsText(m);
            if (m_MetricsText != null) EditorGUILayout.HelpBox(m_MetricsText, MessageType.None);

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Bake the range");
            m_PositionError = EditorGUILayout.FloatField("Max position error (m)", m_PositionError);
            m_RotationError = EditorGUILayout.FloatField("Max rotation error (deg)", m_RotationError);
            m_MuscleError = EditorGUILayout.FloatField("Max muscle error", m_MuscleError);
            EditorGUILayout.BeginHorizontal();
            if (GUILayout.Button("Bake AnimationClip...")) BakeClip(s);
            if (GUILayout.Button("Bake BVH...")) BakeBvh(s);
            EditorGUILayout.EndHorizontal();
        }

        static void DrawLossRow(string label, ReplayWindowModel m, Device controller)
        {
            EditorGUILayout.LabelField(label, "red: switched off (simulated or recorded)");
            Rect r = GUILayoutUtility.GetRect(100f, 6f);
            var spans = new System.Collections.Generic.List<double>();
            int n = m.FrameCount;
            for (int f = 0; f < n; f++)
            {
                if (m.Replay.ControllerTracked(controller, f)) continue;
                int start = f;
                while (f + 1 < n && !m.Replay.ControllerTracked(controller, f + 1)) f++;
                spans.Add(start);
                spans.Add(f + 1);
            }
            EgoSessionAssetEditor.DrawTrackingBar(r, spans.ToArray(), 0, n);
        }

        static string MetricsText(ReplayWindowModel m)
        {
            if (!m.TryGetMetrics(out MetricResults a, out MetricResults? c, out string error)) return error;
            string text = Line("Avatar", a);
            if (c.HasValue) text += "\n" + Line("Comparison", c.Value);
            return text;
        }

        static string Line(string who, in MetricResults r) => string.Format(CultureInfo.InvariantCulture,
            "{0}: MPJPE {1:0.0} mm, hands {2:0.0} mm (untracked {3:0.0} mm), jitter {4:0.0}, {5} frames",
            who, 1000 * r.mpjpe, 1000 * r.hpe, 1000 * r.hpeMasked, r.jitter, r.frames);

        void BakeClip(ReplaySession s)
        {
            string path = EditorUtility.SaveFilePanelInProject("Bake AnimationClip", System.IO.Path.GetFileNameWithoutExtension(s.Path), "anim", "Where the clip goes (an existing clip is not replaced: a new name is taken).");
            if (string.IsNullOrEmpty(path)) return;
            var settings = new BakeSettings { positionError = m_PositionError, rotationErrorDegrees = m_RotationError, muscleError = m_MuscleError };
            if (!ReplayBaker.TryBakeClip(s, s.Model.PlayedRange, settings, AssetDatabase.GenerateUniqueAssetPath(path), ShowProgress, out AnimationClip clip, out string error))
                m_Message = error;
            else m_Message = $"baked {AssetDatabase.GetAssetPath(clip)}";
            m_MessageType = clip == null ? MessageType.Warning : MessageType.Info;
            s.ApplyPose();
        }

        void BakeBvh(ReplaySession s)
        {
            string path = EditorUtility.SaveFilePanel("Bake BVH", "", System.IO.Path.GetFileNameWithoutExtension(s.Path), "bvh");
            if (string.IsNullOrEmpty(path)) return;
            bool ok = ReplayBaker.TryBakeBvh(s, s.Model.PlayedRange, path, ShowProgress, out string error);
            m_Message = ok ? "baked " + path : error;
            m_MessageType = ok ? MessageType.Info : MessageType.Warning;
        }

        static bool ShowProgress(string what, float progress) =>
            !EditorUtility.DisplayCancelableProgressBar("EgoMDM bake", what, progress);
    }
}
