using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The <c>m_Settings</c> block (EgoMDMBodySettings) of the body prefab's YAML, turned into the core tracker's
    /// settings as <c>EgoMDMBodySettings.ToTrackerSettings</c> does, plus the display delay. Read from the prefab
    /// rather than restated, so that the headless golden follows the prefab; a field missing from the block is an
    /// error, not a default.
    /// </summary>
    sealed class PrefabSettings
    {
        public BodyTrackerSettings trackerSettings;
        public float displayDelay;
        public float userHeight;
        public int controllerProfile;
        public int inferenceDevice;
        readonly Dictionary<string, string> _fields;

        PrefabSettings(Dictionary<string, string> fields) { _fields = fields; }

        public static PrefabSettings Read(string prefabPath)
        {
            string[] lines = File.ReadAllLines(prefabPath);
            var fields = new Dictionary<string, string>(StringComparer.Ordinal);
            int start = Array.FindIndex(lines, l => l.TrimEnd() == "  m_Settings:");
            if (start < 0) throw new FormatException(prefabPath + ": no m_Settings block");
            // Nested YAML mappings: a key's path is the keys of the less indented lines above it.
            var path = new List<(int indent, string key)>();
            for (int i = start + 1; i < lines.Length; i++)
            {
                string line = lines[i];
                int indent = line.Length - line.TrimStart(' ').Length;
                if (indent <= 2) break;
                int colon = line.IndexOf(':');
                if (colon < 0) throw new FormatException($"{prefabPath}:{i + 1}: expected 'key: value'");
                string key = line.Substring(indent, colon - indent);
                string value = line.Substring(colon + 1).Trim();
                while (path.Count > 0 && path[path.Count - 1].indent >= indent) path.RemoveAt(path.Count - 1);
                string full = string.Join(".", path.ConvertAll(p => p.key).ToArray());
                full = full.Length == 0 ? key : full + "." + key;
                if (value.Length == 0) path.Add((indent, key));
                else fields[full] = value;
            }
            var s = new PrefabSettings(fields);
            foreach (string l in lines)
                if (l.StartsWith("  m_InferenceDevice:", StringComparison.Ordinal)) s.inferenceDevice = int.Parse(l.Substring(20).Trim(), CultureInfo.InvariantCulture);
            s.userHeight = s.Float("userHeight");
            s.controllerProfile = s.Int("controllerProfile");
            s.displayDelay = s.Float("displayDelay");
            BodyShape shape = BodyShape.Default;
            if (s.userHeight != 0f && !HeightCalibration.TryFromHeight(s.userHeight, out shape, out string error))
                throw new FormatException($"{prefabPath}: the prefab's user height {s.userHeight} is refused ({error})");
            BodyTrackerSettings t = BodyTrackerSettings.For(shape);
            t.samplingSteps = s.Int("samplingSteps");
            t.noiseSeed = unchecked((ulong)(uint)s.Int("noiseSeed"));
            t.noiseRefresh = s.Float("noiseRefresh");
            t.ik = new IkSettings
            {
                leftArm = s.Limb("ik.leftArm"),
                rightArm = s.Limb("ik.rightArm"),
                leftLeg = s.Limb("ik.leftLeg"),
                rightLeg = s.Limb("ik.rightLeg"),
                headAnchorWeight = s.Float("ik.headAnchorWeight"),
                footPlantWeight = s.Float("ik.footPlantWeight"),
            };
            s.trackerSettings = t;
            if (s.displayDelay < 0f || s.displayDelay > 0.1f || !float.IsFinite(s.displayDelay))
                throw new FormatException($"{prefabPath}: display delay {s.displayDelay} outside the component's 0..0.1 s");
            return s;
        }

        /// <summary>The block's fields as <c>key=value</c>, one line, in the prefab's order.</summary>
        public string Describe()
        {
            var parts = new List<string>();
            foreach (KeyValuePair<string, string> kv in _fields) parts.Add(kv.Key + "=" + kv.Value);
            return string.Join(" ", parts.ToArray()) + " inferenceDevice=" + inferenceDevice.ToString(CultureInfo.InvariantCulture);
        }

        string Field(string key)
        {
            if (!_fields.TryGetValue(key, out string v)) throw new FormatException("the prefab's m_Settings has no " + key);
            return v;
        }

        float Float(string key) => float.Parse(Field(key), NumberStyles.Float, CultureInfo.InvariantCulture);
        int Int(string key) => int.Parse(Field(key), NumberStyles.Integer, CultureInfo.InvariantCulture);

        LimbSettings Limb(string key) => new LimbSettings
        {
            targetWeight = Float(key + ".targetWeight"),
            minBendDegrees = Float(key + ".minBendDegrees"),
            maxBendDegrees = Float(key + ".maxBendDegrees"),
            maxReach = Float(key + ".maxReach"),
            softness = Float(key + ".softness"),
        };
    }
}
