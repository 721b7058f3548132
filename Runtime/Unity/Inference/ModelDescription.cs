using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// What the Unity runtime needs from egomdm.json: the tensor widths (<see cref="MotionTensorLayout"/>) and the
    /// pipeline's <see cref="MotionModelInfo"/>. Read once at enable.
    /// </summary>
    public sealed class ModelDescription
    {
        public MotionTensorLayout layout;
        public MotionModelInfo info;

        /// <summary>
        /// Reads the manifest; false with one sentence in <paramref name="error"/> when it is missing, malformed or
        /// does not fit the core's contract.
        /// </summary>
        public static bool TryRead(TextAsset manifest, out ModelDescription description, out string error)
        {
            description = null;
            if (manifest == null)
            {
                error = "no model manifest (egomdm.json) is assigned; assign Runtime/Models/egomdm.json.";
                return false;
            }
            try
            {
                description = Parse(manifest.text, manifest.name);
                error = null;
                return true;
            }
            catch (ArgumentException e)
            {
                error = e.Message;
                return false;
            }
        }

        /// <summary>
        /// Parses egomdm.json with the core's <see cref="ModelManifest"/>, so that Unity and the CLI refuse a model
        /// with the same message (ArgumentException carrying it).
        /// </summary>
        public static ModelDescription Parse(string json, string sourceName)
        {
            ModelManifest m;
            try { m = ModelManifest.Parse(json, sourceName); }
            catch (ModelManifestException e) { throw new ArgumentException(e.Message, e); }
            var layout = new MotionTensorLayout(m.ConditionSize, m.StateSize, m.ContextSize, m.SampleSize);
            string problem = layout.CheckContract();
            if (problem != null) throw new ArgumentException($"{sourceName}: {problem}");
            return new ModelDescription { layout = layout, info = m.ToModelInfo() };
        }
    }
}
