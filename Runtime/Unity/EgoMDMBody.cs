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
    /// A full-body humanoid from a headset and two controllers. Each frame: the device source's readings are
    /// gathered, the controllers moved from grip to wrist and fed (<see cref="DeviceFeed"/>) to the core's
    /// <see cref="BodyTracker"/>, a slot of the batch of every avatar on the same model; in LateUpdate
    /// (<see cref="PoseDecodeScheduler"/>) the batch runs every due 60 Hz tick of all of them (signals, one Sentis
    /// encoder call and K denoiser calls for all) and leaves decode requests, one Burst job decodes and solves the
    /// IK of every avatar in the scene, and each avatar's <see cref="HumanoidDriver"/> writes the interpolated
    /// pose. Model, tracker, driver and buffers are made at OnEnable and released at OnDisable;
    /// frames allocate nothing.
    /// <para>A wrong model (missing asset, names or sizes that do not fit egomdm.json), a non-humanoid Animator, a
    /// mannequin Mecanim refuses, or a network backend that fails while running logs one error and disables the
    /// component; a failing device source, a non-finite pose or no tracked headset for
    /// <see cref="NoHeadsetWarningSeconds"/> logs one warning and holds the last pose.</para>
    /// </summary>
    [AddComponentMenu("EgoMDM/EgoMDM Body")]
    [HelpURL(DocumentationUrl)]
    [DisallowMultipleComponent]
    public sealed class EgoMDMBody : MonoBehaviour
    {
        /// <summary>The page that documents this component (Documentation~/unity-runtime.md).</summary>
        public const string DocumentationUrl = "https://github.com/egomdm/com.egomdm.body/blob/main/Documentation~/unity-runtime.md";

        /// <summary>Seconds of running without a single pose (no tracked headset) before one warning says so.</summary>
        public const double NoHeadsetWarningSeconds = 5.0;

        [SerializeField]
        [Tooltip("The humanoid avatar to drive; leave empty to build a mannequin of the user's size at enable.")]
        Animator m_Animator;

        [SerializeField]
        [Tooltip("The XR Origin's camera floor offset: the tracking space the devices report in. Empty: world space.")]
        Transform m_TrackingSpace;

        [SerializeField]
        [Tooltip("The recurrent encoder (Runtime/Models/egomdm_encoder.onnx).")]
        ModelAsset m_EncoderModel;

        [SerializeField]
        [Tooltip("The denoiser (Runtime/Models/egomdm_denoiser.onnx).")]
        ModelAsset m_DenoiserModel;

        [SerializeField]
        [Tooltip("The model's manifest (Runtime/Models/egomdm.json): sizes and normalisation of the two graphs.")]
        TextAsset m_ModelManifest;

        [SerializeField]
        [Tooltip("Where the networks run: CPU (Burst, no per-frame allocation) or GPU (compute shaders).")]
        InferenceDevice m_InferenceDevice = InferenceDevice.Cpu;

        [SerializeField]
        [Tooltip("Sampling, IK, the user's height, controller offsets and retargeting.")]
        EgoMDMBodySettings m_Settings = EgoMDMBodySettings.Default;

        [SerializeField]
        [Tooltip("Off: the component updates itself every frame. On: nothing happens until Evaluate is called (tests, replays).")]
        bool m_ManualUpdate;

        IDeviceSource m_DeviceSource;
        IDeviceSource m_ActiveSource;
        BodyTracker m_Tracker;
        HumanoidDriver m_Driver;
        Animator m_BuiltMannequin;
        DeviceFeed m_Feed;
        BodyShape m_UserShape;
        BodyPose m_Pose;
        readonly DeviceReading[] m_Readings = new DeviceReading[DevicePose.DeviceCount];
        readonly DevicePose[] m_Samples = new DevicePose[DevicePose.DeviceCount];
        readonly bool[] m_Fresh = new bool[DevicePose.DeviceCount];
        readonly StandingHeightCalibrator m_Calibrator = new StandingHeightCalibrator();
        bool m_Calibrating;
        double m_CalibrationStart = double.NaN;
        double m_LastTime = double.NaN;
        double m_FirstTime = double.NaN;
        bool m_Ready, m_Registered;
        bool m_WarnedSource, m_WarnedPose, m_WarnedNoHeadset;

        /// <summary>The humanoid to drive; null builds a mannequin at enable (<see cref="Mannequin.Build"/>). Takes
        /// effect at the next enable.</summary>
        public Animator animator { get => m_Animator; set => m_Animator = value; }

        /// <summary>Where the devices come from; null uses <see cref="DeviceSources.CreateDefault"/> with
        /// <see cref="trackingSpace"/>. Takes effect at the next enable.</summary>
        public IDeviceSource deviceSource { get => m_DeviceSource; set => m_DeviceSource = value; }

        /// <summary>The XR Origin's camera-floor-offset transform; the pose is written relative to it.</summary>
        public Transform trackingSpace { get => m_TrackingSpace; set => m_TrackingSpace = value; }

        /// <summary>True: Update and LateUpdate do nothing and <see cref="Evaluate"/> drives the avatar.</summary>
        public bool manualUpdate { get => m_ManualUpdate; set => m_ManualUpdate = value; }

        public ModelAsset encoderModel { get => m_EncoderModel; set => m_EncoderModel = value; }
        public ModelAsset denoiserModel { get => m_DenoiserModel; set => m_DenoiserModel = value; }
        public TextAsset modelManifest { get => m_ModelManifest; set => m_ModelManifest = value; }
        public InferenceDevice inferenceDevice { get => m_InferenceDevice; set => m_InferenceDevice = value; }

        /// <summary>The settings; sampling, IK, controller profile, retarget mode, height and display delay apply at once,
        /// the noise seed and refresh at the next enable (they start a session).</summary>
        public EgoMDMBodySettings settings
        {
            get => m_Settings;
            set
            {
                m_Settings = value;
                if (m_Tracker == null) return;
                m_Tracker.SamplingSteps = value.samplingSteps > 0 ? value.samplingSteps : m_Tracker.Sampler.Info.DefaultSamplingSteps;
                m_Tracker.SetIk(value.ik);
                // Tuning applies while playing: the controllers' offsets (the feed keeps what it has gathered), the
                // retargeting and the height. The noise seed and refresh take effect at the next enable (a new session).
                m_Feed.gripToWrist = GripToWrist.For(value.controllerProfile);
                if (m_Driver != null) m_Driver.mode = value.retargetMode;
                if (value.TryGetUserShape(out BodyShape shape, out string heightError))
                {
                    m_UserShape = shape;
                    m_Tracker.SetShape(m_UserShape);
                }
                else Debug.LogWarning($"EgoMDM Body '{name}': {heightError}; the body is unchanged.", this);
            }
        }

        /// <summary>Model loaded and avatar bound: the component is running.</summary>
        public bool isReady => m_Ready;

        /// <summary>The pose last written to the avatar (tracking space; the rest pose before the first).</summary>
        public ref readonly BodyPose currentPose => ref m_Pose;

        /// <summary>The user's body the tracker decodes with.</summary>
        public BodyShape userShape => m_UserShape;

        /// <summary>Raised after every frame that wrote a new pose.</summary>
        public event Action<EgoMDMBody> poseUpdated;

        /// <summary>Raised when <see cref="StartHeightCalibration"/> has measured the user (the height is in
        /// <see cref="settings"/>).</summary>
        public event Action<EgoMDMBody> heightCalibrated;

        /// <summary>Whether a standing height measurement is running.</summary>
        public bool isCalibratingHeight => m_Calibrating;

        /// <summary>
        /// Changes the user's height (m; 0: the default body) now: decoding and the avatar's scale follow from the
        /// next tick. False, with a warning, for a height the core refuses (the body is unchanged).
        /// </summary>
        public bool SetUserHeight(float metres)
        {
            EgoMDMBodySettings s = m_Settings;
            s.userHeight = metres;
            if (!s.TryGetUserShape(out BodyShape shape, out string error))
            {
                Debug.LogWarning($"EgoMDM Body '{name}': {error}; the body is unchanged.", this);
                return false;
            }
            m_Settings.userHeight = metres;
            m_UserShape = shape;
            m_Tracker?.SetShape(m_UserShape);
            return true;
        }

        /// <summary>
        /// Measures the user's height from the headset while they stand still and look ahead
        /// (<see cref="StandingHeightCalibrator"/>; the tracking space's origin must be on the floor); when it
        /// succeeds the height is applied as by <see cref="SetUserHeight"/> and <see cref="heightCalibrated"/> is
        /// raised. A measurement that has not succeeded after <see cref="HeightCalibrationTimeoutSeconds"/> of headset
        /// samples stops with one warning giving the calibrator's last reason (the height is unchanged). Frames during
        /// a measurement may allocate the calibrator's refusal messages.
        /// </summary>
        public void StartHeightCalibration()
        {
            m_Calibrator.Clear();
            m_Calibrating = true;
            m_CalibrationStart = double.NaN;
        }

        /// <summary>Seconds of headset samples after which an unsuccessful height measurement gives up.</summary>
        public const double HeightCalibrationTimeoutSeconds = 10.0;

        public void CancelHeightCalibration() => m_Calibrating = false;

        void CalibrationStep(in DevicePose hmd)
        {
            m_Calibrator.Add(hmd);
            if (double.IsNaN(m_CalibrationStart)) m_CalibrationStart = hmd.timestamp;
            if (!m_Calibrator.TryCalibrate(out _, out float height, out string refusal))
            {
                if (hmd.timestamp - m_CalibrationStart < HeightCalibrationTimeoutSeconds) return;
                m_Calibrating = false;
                Debug.LogWarning($"EgoMDM Body '{name}': the height measurement gave up after {HeightCalibrationTimeoutSeconds:0} s ({refusal}); the height is unchanged.", this);
                return;
            }
            m_Calibrating = false;
            if (SetUserHeight(height)) heightCalibrated?.Invoke(this);
        }

        void OnEnable()
        {
            if (TryStart(out string error)) return;
            Debug.LogError($"EgoMDM Body '{name}': {error} The component disables itself.", this);
            Stop();
            enabled = false;
        }

        void OnDisable() => Stop();

        void Update()
        {
            // The device sources time their readings on the Input System's clock, which runs on realtimeSinceStartup's
            // timeline; ticking on another clock (unscaled time differs in the editor) would hold every sample back.
            if (m_ManualUpdate || !m_Ready) return;
            Tick(Time.realtimeSinceStartupAsDouble);
        }

        void LateUpdate()
        {
            if (m_ManualUpdate || !m_Ready) return;
            PoseDecodeScheduler.RunFrame(Time.frameCount);
        }

        /// <summary>
        /// Reads the devices, runs the ticks due at <paramref name="time"/> (seconds, the devices' clock), decodes
        /// and solves them (the decode job, completed here) and writes the avatar. Does nothing unless
        /// <see cref="isReady"/>.
        /// </summary>
        public void Evaluate(double time)
        {
            if (!m_Ready) return;
            Tick(time);
            // One avatar alone: its tracker runs through the shared model as a batch of one.
            try
            {
                m_Tracker.Update(time);
            }
            catch (Exception e)
            {
                FailModel(e);
                return;
            }
            PoseDecodeScheduler.RunOne(this);
        }

        bool TryStart(out string error)
        {
            if (!ModelDescription.TryRead(m_ModelManifest, out ModelDescription description, out error)) return false;
            if (!m_Settings.TryGetUserShape(out m_UserShape, out string heightError))
            {
                error = $"the user's height in the settings is refused ({heightError}); enter 0 for the default body.";
                return false;
            }
            // The tracker is a slot of the batch of every avatar on this model (PoseDecodeScheduler, InferenceGroup).
            if (!PoseDecodeScheduler.Join(this, m_EncoderModel, m_DenoiserModel, m_ModelManifest, description, m_InferenceDevice,
                    m_Settings.ToTrackerSettings(), out m_Tracker, out error))
                return false;
            m_Registered = true;
            m_Tracker.DeferDecode = true;
            Animator target = m_Animator;
            if (target == null)
            {
                try
                {
                    m_BuiltMannequin = Mannequin.Build(transform, m_UserShape);
                }
                catch (Exception e) when (e is ArgumentException || e is InvalidOperationException)
                {
                    error = $"no Animator is assigned and the mannequin could not be built ({e.Message}).";
                    return false;
                }
                target = m_BuiltMannequin;
                if (target == null) { error = "no Animator is assigned and no mannequin could be built."; return false; }
            }
            if (!HumanoidDriver.TryCreate(target, out m_Driver, out string driverError))
            {
                error = $"the avatar cannot be driven: {driverError}";
                return false;
            }
            m_Driver.mode = m_Settings.retargetMode;
            m_ActiveSource = m_DeviceSource ?? DeviceSources.CreateDefault(m_TrackingSpace);
            if (m_ActiveSource == null)
            {
                error = "no device source: assign deviceSource, or install OpenXR so that the default XR source exists.";
                return false;
            }
            m_Feed = DeviceFeed.Create(GripToWrist.For(m_Settings.controllerProfile));
            m_Pose = BodyPose.Rest(m_UserShape, Vec3.Zero);
            m_LastTime = m_FirstTime = double.NaN;
            m_WarnedSource = m_WarnedPose = m_WarnedNoHeadset = false;
            m_Calibrating = false;
            m_Ready = true;
            return true;
        }

        void Stop()
        {
            m_Ready = false;
            if (m_Registered) PoseDecodeScheduler.Leave(this);
            m_Registered = false;
            m_Driver?.Dispose();
            m_Driver = null;
            m_Tracker = null;
            m_ActiveSource = null;
            if (m_BuiltMannequin != null) Destroy(m_BuiltMannequin.gameObject);
            m_BuiltMannequin = null;
        }

        void Tick(double time)
        {
            Span<DeviceReading> readings = m_Readings;
            for (int d = 0; d < readings.Length; d++) readings[d] = DeviceReading.Disconnected(time);
            try
            {
                m_ActiveSource.Read(readings);
            }
            catch (Exception e)
            {
                // A source that throws is treated as no devices this frame: the tracker holds the pose.
                if (!m_WarnedSource) Debug.LogWarning($"EgoMDM Body '{name}': the device source failed ({e.Message}); holding the pose.", this);
                m_WarnedSource = true;
                for (int d = 0; d < readings.Length; d++) readings[d] = DeviceReading.Disconnected(time);
            }
            m_Feed.Feed(readings, m_Samples, m_Fresh, m_Tracker);
            if (m_Calibrating && m_Fresh[(int)Device.Head]) CalibrationStep(m_Samples[(int)Device.Head]);
            // The ticks themselves run in the scheduler's batch (LateUpdate) or in Evaluate.
            m_LastTime = time;
            if (double.IsNaN(m_FirstTime)) m_FirstTime = time;
            if (!m_WarnedNoHeadset && !m_Tracker.HasPose && time - m_FirstTime > NoHeadsetWarningSeconds)
            {
                m_WarnedNoHeadset = true;
                Debug.LogWarning($"EgoMDM Body '{name}': no tracked headset after {NoHeadsetWarningSeconds:0} s; the body waits " +
                                 "for one (is an OpenXR runtime active, and OpenXR ticked in XR Plug-in Management?).", this);
            }
        }

        /// <summary>The batch's model failed while running (a lost GPU device, a worker that cannot run): it would fail
        /// again every frame, so the avatar says so once and disables itself.</summary>
        internal void FailModel(Exception e)
        {
            Debug.LogError($"EgoMDM Body '{name}': the model failed while running ({e.GetType().Name}: {e.Message}). The component disables itself.", this);
            enabled = false;
        }

        /// <summary>The devices' time of this frame's readings (NaN before the first): the time the batch runs this
        /// avatar's ticks to.</summary>
        internal double frameTime => m_LastTime;

        /// <summary>This avatar's batch and slot while it runs (null, -1 otherwise).</summary>
        internal (InferenceGroup group, int slot) inferenceSlot { get; set; } = (null, -1);

        /// <summary>Copies this frame's decode requests into <paramref name="destination"/>; returns how many.</summary>
        internal int CollectRequests(Span<DecodeRequest> destination)
        {
            if (!m_Ready) return 0;
            int n = Math.Min(m_Tracker.PendingDecodeCount, destination.Length);
            for (int i = 0; i < n; i++) destination[i] = m_Tracker.PendingDecode(i);
            return n;
        }

        /// <summary>Takes the decoded poses back, samples the display pose and writes the avatar.</summary>
        internal void ApplyPoses(ReadOnlySpan<BodyPose> decoded)
        {
            if (!m_Ready) return;
            if (decoded.Length == m_Tracker.PendingDecodeCount) m_Tracker.CompleteDecode(decoded);
            else m_Tracker.CompletePendingInline();
            if (!m_Tracker.HasPose || double.IsNaN(m_LastTime)) return;
            BodyPose display = m_Pose;
            m_Tracker.Sample(m_LastTime - m_Settings.SanitizedDisplayDelay, ref display);
            if (!IsFinite(display))
            {
                if (!m_WarnedPose) Debug.LogWarning($"EgoMDM Body '{name}': a non-finite pose was produced; holding the last one.", this);
                m_WarnedPose = true;
                return;
            }
            m_Pose = display;
            m_Driver.Apply(m_Pose, m_UserShape, m_TrackingSpace);
            // One avatar's failing listener must not keep the other avatars of the frame from being written.
            try { poseUpdated?.Invoke(this); }
            catch (Exception e) { Debug.LogException(e, this); }
        }

        static bool IsFinite(in BodyPose pose)
        {
            if (!pose.rootPosition.IsFinite) return false;
            for (int j = 0; j < Skeleton.JointCount; j++)
                if (!pose.Position(j).IsFinite || !pose.GlobalRotation(j).IsFinite) return false;
            return true;
        }
    }
}
