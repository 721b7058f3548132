using System;
using System.Globalization;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// The session's inspector: span, devices and their rates, a tracking timeline (one row per device, a red bar
    /// where it was untracked), the ground truth, licence and source, every tag and the reader's findings.
    /// </summary>
    [CustomEditor(typeof(EgoSessionAsset))]
    public sealed class EgoSessionAssetEditor : UnityEditor.Editor
    {
        internal static readonly Color TrackedColor = new Color(0.25f, 0.6f, 0.3f, 1f);
        internal static readonly Color LostColor = new Color(0.85f, 0.2f, 0.15f, 1f);

        public override void OnInspectorGUI()
        {
            var asset = (EgoSessionAsset)target;
            if (!asset.isReadable)
            {
                EditorGUILayout.HelpBox("Not a readable session: " + asset.error + "\nThe file is kept as it is; nothing was changed.", MessageType.Error);
                return;
            }
            foreach (string line in asset.damage) EditorGUILayout.HelpBox(line, MessageType.Warning);
            if (asset.replayProblem != null) EditorGUILayout.HelpBox(asset.replayProblem, MessageType.Warning);

            EditorGUILayout.LabelField("Duration", Seconds(asset.duration));
            EditorGUILayout.LabelField("File", RecordingReadout.Size(asset.fileBytes) + ", format 1." + asset.minorVersion);
            EditorGUILayout.LabelField("Ground truth", asset.hasGroundTruth
                ? string.Format(CultureInfo.InvariantCulture, "{0} frames at {1:0.#} Hz", asset.groundTruthFrames, asset.groundTruthRate)
                : "none (no recorded body: no ghost, no metrics)");
            EditorGUILayout.LabelField("User height", asset.userHeight > 0f ? asset.userHeight.ToString("0.00 m", CultureInfo.InvariantCulture) : "unknown");
            EditorGUILayout.LabelField("Licence", string.IsNullOrEmpty(asset.licence) ? "not stated" : asset.licence);
            EditorGUILayout.LabelField("Source", string.IsNullOrEmpty(asset.source) ? "not stated" : asset.source);

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Devices and tracking (red: untracked)");
            foreach (EgoSessionAsset.DeviceRow d in asset.devices)
            {
                EditorGUILayout.LabelField(d.name, string.Format(CultureInfo.InvariantCulture,
                    "{0} samples, {1:0.#} Hz measured{2}", d.sampleCount, d.measuredRate,
                    d.nominalRate > 0f ? string.Format(CultureInfo.InvariantCulture, " ({0:0.#} Hz nominal)", d.nominalRate) : ""));
                DrawTrackingBar(GUILayoutUtility.GetRect(100f, 8f), d.untracked, asset.startTime, asset.endTime);
            }

            EditorGUILayout.Space();
            EditorGUILayout.LabelField("Tags");
            foreach (string t in asset.tags) EditorGUILayout.LabelField(t);

            EditorGUILayout.Space();
            if (asset.canReplay && GUILayout.Button("Open in the Replay window")) ReplayWindow.Open(asset);
        }

        /// <summary>A bar over the session's span, green where tracked and red over each untracked span.</summary>
        internal static void DrawTrackingBar(Rect rect, double[] untracked, double start, double end)
        {
            EditorGUI.DrawRect(rect, TrackedColor);
            for (int i = 0; i + 1 < untracked.Length; i += 2)
            {
                new TimeRange(untracked[i], untracked[i + 1]).Normalize(start, end, out float left, out float right);
                float w = Math.Max(1f, (right - left) * rect.width);
                EditorGUI.DrawRect(new Rect(rect.x + left * rect.width, rect.y, w, rect.height), LostColor);
            }
        }

        static string Seconds(double s) => s.ToString("0.00 s", CultureInfo.InvariantCulture);
    }
}
