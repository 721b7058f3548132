using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// The EgoMDM Body's inspector: the model and avatar, then the tuning (sampling steps K, noise, the IK of each
    /// limb with its bend limits, weight and soft reach, the head anchor and the foot plant, the controller profile's
    /// grip-to-wrist offsets, the user's height) with an IK preset menu (<see cref="IkPresets"/>). Every change goes
    /// through SerializedObject (so it has Undo) and is applied live: to the running body in play mode and to the
    /// replay window's avatar when it replays this body. In the Scene view: the pose's joints, each limb's IK orbit
    /// circle (where its elbow or knee can swing), the devices, and the replay's ghosts.
    /// </summary>
    [CustomEditor(typeof(EgoMDMBody))]
    public sealed class EgoMDMBodyEditor : UnityEditor.Editor
    {
        static readonly string[] ModelFields = { "m_Animator", "m_TrackingSpace", "m_EncoderModel", "m_DenoiserModel", "m_ModelManifest", "m_InferenceDevice", "m_ManualUpdate" };
        static readonly string[] TuningFields = { "samplingSteps", "noiseSeed", "noiseRefresh", "userHeight", "controllerProfile", "retargetMode", "displayDelay" };
        static readonly string[] IkFields = { "leftArm", "rightArm", "leftLeg", "rightLeg", "headAnchorWeight", "footPlantWeight", "outputFilter" };

        internal static readonly Color JointColor = new Color(0.3f, 0.8f, 1f, 1f);
        internal static readonly Color OrbitColor = new Color(1f, 0.85f, 0.2f, 1f);
        internal static readonly Color GroundTruthColor = new Color(0.2f, 0.9f, 0.3f, 1f);
        internal static readonly Color ComparisonColor = new Color(1f, 0.5f, 0.1f, 1f);
        internal static readonly Color TrackedColor = new Color(0.2f, 0.9f, 0.3f, 1f);
        internal static readonly Color UntrackedColor = new Color(0.9f, 0.2f, 0.15f, 1f);

        public override void OnInspectorGUI()
        {
            var body = (EgoMDMBody)target;
            serializedObject.Update();
            foreach (string f in ModelFields) EditorGUILayout.PropertyField(serializedObject.FindProperty(f), true);

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Tuning (applies live)");
            SerializedProperty settings = serializedObject.FindProperty("m_Settings");
            foreach (string f in TuningFields) EditorGUILayout.PropertyField(settings.FindPropertyRelative(f), true);

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("IK");
            string current = PresetName(body.settings.ik);
            string[] options = new string[IkPresets.Names.Length + 1];
            for (int i = 0; i < IkPresets.Names.Length; i++) options[i] = IkPresets.Names[i];
            options[options.Length - 1] = "Custom";
            int index = current == null ? options.Length - 1 : System.Array.IndexOf(IkPresets.Names, current);
            int chosen = EditorGUILayout.Popup("Preset", index, options);
            SerializedProperty ik = settings.FindPropertyRelative("ik");
            foreach (string f in IkFields) EditorGUILayout.PropertyField(ik.FindPropertyRelative(f), true);

            bool changed = serializedObject.ApplyModifiedProperties();
            if (chosen != index && chosen < IkPresets.Names.Length)
            {
                Undo.RecordObject(body, "Apply IK preset " + IkPresets.Names[chosen]);
                EgoMDMBodySettings s = body.settings;
                s.ik = IkPresets.Get(IkPresets.Names[chosen]);
                body.settings = s;
                EditorUtility.SetDirty(body);
                PrefabUtility.RecordPrefabInstancePropertyModifications(body);
                changed = true;
            }
            if (changed) ApplyLive(body);

            if (ReplaySession.Active != null && ReplaySession.Active.Body == body)
                EditorGUILayout.HelpBox("Replaying " + System.IO.Path.GetFileName(ReplaySession.Active.Path) + ": IK changes re-run the replay.", MessageType.Info);
        }

        /// <summary>The preset the IK equals (an unset block is the default), or null.</summary>
        internal static string PresetName(in IkSettings ik) => ik.IsUnset ? IkPresets.Names[0] : IkPresets.NameOf(ik);

        /// <summary>Pushes the serialised settings into the running tracker and the replay.</summary>
        internal static void ApplyLive(EgoMDMBody body)
        {
            body.settings = body.settings;
            ReplaySession.SettingsChanged(body);
        }

        void OnSceneGUI()
        {
            var body = (EgoMDMBody)target;
            ReplaySession replay = ReplaySession.Active != null && ReplaySession.Active.Body == body ? ReplaySession.Active : null;
            if (replay != null && replay.Model != null && replay.Model.ShownFrame >= 0)
            {
                ReplayWindowModel m = replay.Model;
                int frame = m.ShownFrame;
                DrawPose(replay.Model.Replay.CurrentPose, replay.ToWorld, JointColor, true);
                if (m.ShowGroundTruth) DrawJoints(m.GroundTruthJoints(frame), replay.ToWorld, GroundTruthColor);
                if (m.ShowComparison && m.Comparison != null && m.Comparison.CurrentFrame >= 0)
                    DrawPose(m.Comparison.CurrentPose, replay.ToWorld, ComparisonColor, false);
                // Frames dropped by an edit or an IK change are not readable until computed again.
                for (int d = 0; d < DevicePose.DeviceCount && frame < m.Replay.CachedFrames; d++)
                {
                    Vec3 p = m.Replay.DevicePosition(frame, (Device)d, out bool tracked);
                    DrawDevice(replay.ToWorld(p), tracked, ((Device)d).ToString());
                }
                return;
            }
            if (!body.isReady) return;
            System.Func<Vec3, Vector3> world = p => body.trackingSpace != null ? body.trackingSpace.TransformPoint(p.ToVector3()) : p.ToVector3();
            DrawPose(body.currentPose, world, JointColor, true);
            if (body.deviceSource is RecordingDeviceSource source)
            {
                System.ReadOnlySpan<DeviceReading> r = source.LastReadings;
                for (int d = 0; d < r.Length; d++)
                    if (r[d].connected) DrawDevice(world(r[d].position), r[d].isTracked, ((Device)d).ToString());
            }
        }

        static readonly Limb[] Limbs = { Limb.LeftArm, Limb.RightArm, Limb.LeftLeg, Limb.RightLeg };

        static void DrawPose(in BodyPose pose, System.Func<Vec3, Vector3> world, Color color, bool orbits)
        {
            System.Span<Vec3> joints = stackalloc Vec3[Skeleton.JointCount];
            pose.CopyPositions(joints);
            DrawJoints(joints, world, color);
            if (!orbits) return;
            Handles.color = OrbitColor;
            foreach (Limb limb in Limbs)
            {
                if (!IkOrbitCircle.TryOf(joints[Skeleton.LimbParent(limb)], joints[Skeleton.LimbMid(limb)], joints[Skeleton.LimbChild(limb)], out IkOrbitCircle c)) continue;
                Vector3 center = world(c.Center);
                Vector3 normal = world(c.Center + c.Normal) - center;
                Handles.DrawWireDisc(center, normal, c.Radius);
            }
        }

        static void DrawJoints(System.ReadOnlySpan<Vec3> joints, System.Func<Vec3, Vector3> world, Color color)
        {
            if (joints.Length < Skeleton.JointCount) return;
            Handles.color = color;
            for (int j = 0; j < Skeleton.JointCount; j++)
            {
                Vector3 p = world(joints[j]);
                Handles.DrawWireCube(p, new Vector3(0.02f, 0.02f, 0.02f));
                int parent = Skeleton.Parent(j);
                if (parent >= 0) Handles.DrawLine(world(joints[parent]), p);
            }
        }

        static void DrawDevice(Vector3 p, bool tracked, string label)
        {
            Handles.color = tracked ? TrackedColor : UntrackedColor;
            Handles.DrawWireCube(p, new Vector3(0.06f, 0.06f, 0.06f));
            Handles.Label(p, tracked ? label : label + " (untracked)");
        }
    }
}
