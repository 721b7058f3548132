using System.Globalization;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// Window > EgoMDM > Recorder: starts and stops an <see cref="EgoMDMRecorder"/> in play mode and shows the
    /// recording as it is written: elapsed time, file size, samples and frames, and where each device lost
    /// tracking. Window > EgoMDM > Start or Stop Recording (Ctrl/Cmd+Alt+R) toggles the selected recorder, or the
    /// scene's first. A folder that cannot be written is refused here with the reason; nothing is overwritten.
    /// </summary>
    public sealed class RecorderWindow : EditorWindow
    {
        [SerializeField] EgoMDMRecorder m_Recorder;
        double m_LastRepaint;

        [MenuItem("Window/EgoMDM/Recorder")]
        public static RecorderWindow Open() => GetWindow<RecorderWindow>("EgoMDM Recorder");

        [MenuItem("Window/EgoMDM/Start or Stop Recording %&r")]
        public static void ToggleRecording()
        {
            EgoMDMRecorder r = FindRecorder();
            if (r == null) { Debug.LogWarning("EgoMDM: no EgoMDM Recorder in the scene (add one to the EgoMDM Body)."); return; }
            Toggle(r);
        }

        static EgoMDMRecorder FindRecorder()
        {
            GameObject selected = Selection.activeGameObject;
            EgoMDMRecorder r = selected != null ? selected.GetComponent<EgoMDMRecorder>() : null;
            return r != null ? r : Object.FindFirstObjectByType<EgoMDMRecorder>();
        }

        static void Toggle(EgoMDMRecorder r)
        {
            if (r.isRecording) { r.StopRecording(); Debug.Log("EgoMDM: recorded " + r.lastPath, r); return; }
            if (!r.StartRecording()) Debug.LogWarning("EgoMDM: cannot record: " + r.lastError, r);
        }

        void OnEnable() => EditorApplication.update += OnEditorUpdate;
        void OnDisable() => EditorApplication.update -= OnEditorUpdate;

        void OnEditorUpdate()
        {
            if (m_Recorder == null || !m_Recorder.isRecording) return;
            double now = EditorApplication.timeSinceStartup;
            if (now - m_LastRepaint < 0.2) return;
            m_LastRepaint = now;
            Repaint();
        }

        void OnGUI()
        {
            if (m_Recorder == null) m_Recorder = FindRecorder();
            m_Recorder = (EgoMDMRecorder)EditorGUILayout.ObjectField("Recorder", m_Recorder, typeof(EgoMDMRecorder), true);
            if (m_Recorder == null)
            {
                EditorGUILayout.HelpBox("Add an EgoMDM Recorder to the EgoMDM Body (Add Component > EgoMDM > EgoMDM Recorder).", MessageType.Info);
                return;
            }
            if (!EditorApplication.isPlaying) EditorGUILayout.HelpBox("Recording runs in play mode: the devices and the body run only then.", MessageType.Info);

            if (!m_Recorder.isRecording)
            {
                string folder = EditorGUILayout.TextField("Folder", m_Recorder.folder);
                string file = EditorGUILayout.TextField("File name", m_Recorder.fileName);
                if (folder != m_Recorder.folder || file != m_Recorder.fileName)
                {
                    Undo.RecordObject(m_Recorder, "Change recording folder");
                    m_Recorder.folder = folder;
                    m_Recorder.fileName = file;
                    EditorUtility.SetDirty(m_Recorder);
                }
                if (GUILayout.Button("Choose folder..."))
                {
                    string chosen = EditorUtility.OpenFolderPanel("Recording folder", m_Recorder.resolvedFolder, "");
                    if (!string.IsNullOrEmpty(chosen)) { Undo.RecordObject(m_Recorder, "Change recording folder"); m_Recorder.folder = chosen; }
                }
                EditorGUILayout.LabelField("Writes to", m_Recorder.resolvedFolder);
            }

            if (EditorApplication.isPlaying && GUILayout.Button(m_Recorder.isRecording ? "Stop recording" : "Start recording")) Toggle(m_Recorder);
            if (m_Recorder.lastError != null) EditorGUILayout.HelpBox(m_Recorder.lastError, MessageType.Error);

            SessionRecorder rec = m_Recorder.recorder;
            if (rec == null) return;
            EditorGUILayout.Space();
            EditorGUILayout.LabelField(m_Recorder.isRecording ? "Recording" : "Last recording", m_Recorder.lastPath);
            EditorGUILayout.LabelField("Elapsed", RecordingReadout.Elapsed(rec.ElapsedSeconds));
            EditorGUILayout.LabelField("Size", RecordingReadout.Size(rec.BytesWritten));
            EditorGUILayout.LabelField("Samples, frames", string.Format(CultureInfo.InvariantCulture, "{0}, {1}", rec.SampleCount, rec.FrameCount));
            var markers = rec.TrackingLossMarkers;
            EditorGUILayout.LabelField("Tracking lost", markers.Count == 0 ? "never" : markers.Count + " time(s)");
            foreach (TrackingLossMarker marker in markers) EditorGUILayout.LabelField("", marker.ToString());
        }
    }
}
