using System;
using System.IO;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// Records what the devices reported and what the body did into a session (.egosession) while playing:
    /// each frame's readings as the body was given them and each pose it showed, as ground truth. The file is
    /// written as it goes (chunks flushed as they fill, each second forced to disk), so a crash loses at most
    /// the last second; an existing file is never replaced (<c>name (1).egosession</c>, then <c>(2)</c>, ... is taken instead).
    /// <para>The component puts a <see cref="RecordingDeviceSource"/> between the body and its device source at
    /// Awake (it runs before the body's OnEnable); added to a body that is already running, it restarts the body
    /// once so that the body reads through it. A folder that cannot be written refuses to start
    /// (<see cref="lastError"/>); a write failing mid-recording stops the recording and keeps what was written.</para>
    /// </summary>
    [AddComponentMenu("EgoMDM/EgoMDM Recorder")]
    [HelpURL(DocumentationUrl)]
    [RequireComponent(typeof(EgoMDMBody))]
    [DisallowMultipleComponent]
    [DefaultExecutionOrder(-1000)]
    public sealed class EgoMDMRecorder : MonoBehaviour
    {
        public const string DocumentationUrl = "https://github.com/egomdm/com.egomdm.body/blob/main/Documentation~/recorder.md";
        public const string DefaultFolderName = "EgoMDM Sessions";

        [SerializeField]
        [Tooltip("Where sessions are written; empty: the persistent data path's 'EgoMDM Sessions' folder.")]
        string m_Folder = "";

        [SerializeField]
        [Tooltip("The session's file name, without extension; an existing file is never replaced (a number is added).")]
        string m_FileName = "session";

        [SerializeField]
        [Tooltip("Also record the body's poses as the session's ground truth (replays can then show the recorded body as a ghost).")]
        bool m_RecordBody = true;

        [SerializeField]
        [Tooltip("Start recording when the component starts.")]
        bool m_RecordOnStart;

        EgoMDMBody m_Body;
        RecordingDeviceSource m_Source;
        LiveRecording m_Recording;
        string m_LastError;
        string m_LastPath;
        bool m_WarnedFault;

        public string folder { get => m_Folder; set => m_Folder = value; }
        public string fileName { get => m_FileName; set => m_FileName = value; }
        public bool recordBody { get => m_RecordBody; set => m_RecordBody = value; }
        public bool recordOnStart { get => m_RecordOnStart; set => m_RecordOnStart = value; }

        /// <summary>The folder sessions go to (<see cref="folder"/>, or the default under the persistent data path).</summary>
        public string resolvedFolder => string.IsNullOrEmpty(m_Folder) ? Path.Combine(Application.persistentDataPath, DefaultFolderName) : m_Folder;

        public bool isRecording => m_Recording != null && m_Recording.IsRecording;
        /// <summary>The recording now or last made (null before the first).</summary>
        public SessionRecorder recorder => m_Recording?.Recorder;
        /// <summary>The file being written, or the last one written.</summary>
        public string lastPath => m_LastPath;
        /// <summary>Why the last start failed or the recording stopped by itself, or null.</summary>
        public string lastError => m_Recording != null && m_Recording.Recorder.IsFaulted ? m_Recording.Recorder.Error : m_LastError;

        public EgoMDMBody body => m_Body != null ? m_Body : (m_Body = GetComponent<EgoMDMBody>());

        void Awake()
        {
            Install();
        }

        void Start()
        {
            if (m_RecordOnStart) StartRecording();
        }

        void OnDisable() => StopRecording();

        void OnApplicationPause(bool paused)
        {
            if (paused && isRecording) m_Recording.Recorder.Flush(true);
        }

        void Install()
        {
            EgoMDMBody b = body;
            if (b == null) return;
            if (b.deviceSource is RecordingDeviceSource existing) { m_Source = existing; return; }
            IDeviceSource inner = b.deviceSource ?? DeviceSources.CreateDefault(b.trackingSpace);
            if (inner == null) return;
            m_Source = new RecordingDeviceSource(inner);
            b.deviceSource = m_Source;
            if (b.isReady && b.enabled)
            {
                // The body picks its source at enable: restart it so that it reads through the recorder.
                b.enabled = false;
                b.enabled = true;
            }
        }

        /// <summary>
        /// Starts a new session file. False, with <see cref="lastError"/>, when not playing, when the body has no
        /// device source, or when the folder cannot be written (nothing is created or replaced then).
        /// </summary>
        public bool StartRecording()
        {
            if (isRecording) return true;
            m_LastError = null;
            m_WarnedFault = false;
            if (!Application.isPlaying) { m_LastError = "recording needs play mode (the devices and the body run only then)."; return false; }
            if (m_Source == null) Install();
            if (m_Source == null) { m_LastError = "the body has no device source to record (assign one, or install OpenXR)."; return false; }
            EgoMDMBody b = body;
            EgoMDMBodySettings s = b.settings;
            try
            {
                double unix = (DateTime.UtcNow - new DateTime(1970, 1, 1, 0, 0, 0, DateTimeKind.Utc)).TotalSeconds;
                var tags = new[]
                {
                    new System.Collections.Generic.KeyValuePair<string, string>("unity", Application.unityVersion),
                    new System.Collections.Generic.KeyValuePair<string, string>("scene_object", name),
                };
                m_Recording = LiveRecording.Start(resolvedFolder, m_FileName, b.userShape, s.userHeight, s.controllerProfile, unix,
                    SessionRecorderSettings.Default, tags);
            }
            catch (SessionRecordingException e)
            {
                m_LastError = e.Message;
                m_Recording = null;
                return false;
            }
            m_LastPath = m_Recording.Recorder.Path;
            m_Source.Listener = OnReadings;
            b.poseUpdated += OnPose;
            return true;
        }

        /// <summary>Writes what is pending and closes the file; does nothing when not recording.</summary>
        public void StopRecording()
        {
            if (m_Source != null) m_Source.Listener = null;
            if (m_Body != null) m_Body.poseUpdated -= OnPose;
            m_Recording?.Stop();
        }

        void OnReadings(ReadOnlySpan<DeviceReading> readings)
        {
            if (m_Recording == null) return;
            m_Recording.AddReadings(readings);
            CheckFault();
        }

        void OnPose(EgoMDMBody b)
        {
            if (m_Recording == null || !m_RecordBody) return;
            // The body shows the pose it sampled one display delay behind the time it read its devices at this frame
            // (its Update's clock reading, or Evaluate's time): the clock now, later in the frame, is not that time.
            m_Recording.AddPose(b.frameTime - b.settings.SanitizedDisplayDelay, b.currentPose);
            CheckFault();
        }

        void CheckFault()
        {
            if (m_WarnedFault || !m_Recording.Recorder.IsFaulted) return;
            m_WarnedFault = true;
            Debug.LogError($"EgoMDM Recorder '{name}': the recording stopped ({m_Recording.Recorder.Error}); what was written is kept in {m_LastPath}.", this);
            StopRecording();
        }
    }
}
