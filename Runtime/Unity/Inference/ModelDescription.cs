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
        /// does not fit the core's contract. Parsing lives in <see cref="Parse"/> alone, so that it can switch to
        /// the core's <c>ModelManifest.Parse</c> when that moves into EgoMDM.Core.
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

        /// <summary>The one place that parses egomdm.json (ArgumentException for a manifest that does not fit).</summary>
        public static ModelDescription Parse(string json, string sourceName)
        {
            ManifestJson m;
            try { m = JsonUtility.FromJson<ManifestJson>(json); }
            catch (Exception e) { throw new ArgumentException($"{sourceName} is not valid JSON ({e.Message}).", e); }
            if (m == null || m.format != "egomdm-model")
                throw new ArgumentException($"{sourceName} is not an EgoMDM model manifest (format '{m?.format}', expected 'egomdm-model').");
            if (string.IsNullOrEmpty(m.version) || !m.version.StartsWith("1.", StringComparison.Ordinal))
                throw new ArgumentException($"{sourceName} has version '{m.version}'; this package reads version 1.x.");
            MotionModelMode mode;
            if (m.mode == "diffusion") mode = MotionModelMode.Diffusion;
            else if (m.mode == "regression") mode = MotionModelMode.Regression;
            else throw new ArgumentException($"{sourceName} has mode '{m.mode}', expected 'diffusion' or 'regression'.");
            var layout = new MotionTensorLayout(m.cond_dim, m.hidden, m.ctx_dim, m.x_dim);
            string problem = layout.CheckContract();
            if (problem != null) throw new ArgumentException($"{sourceName}: {problem}");
            if (m.x_mean == null || m.x_std == null || m.x_mean.Length != m.x_dim || m.x_std.Length != m.x_dim)
                throw new ArgumentException($"{sourceName}: x_mean and x_std need {m.x_dim} values each.");
            int trainingSteps = m.diffusion != null && m.diffusion.steps > 0 ? m.diffusion.steps : 1000;
            int defaultSteps = m.default_sampling_steps > 0 ? m.default_sampling_steps : 5;
            return new ModelDescription
            {
                layout = layout,
                info = new MotionModelInfo(mode, m.x_mean, m.x_std, defaultSteps, trainingSteps),
            };
        }

        // Field names are the JSON's keys; JsonUtility assigns them by name.
#pragma warning disable CS0649
        [Serializable]
        sealed class ManifestJson
        {
            public string format;
            public string version;
            public string mode;
            public int cond_dim;
            public int x_dim;
            public int hidden;
            public int ctx_dim;
            public int default_sampling_steps;
            public float[] x_mean;
            public float[] x_std;
            public DiffusionJson diffusion;
        }

        [Serializable]
        sealed class DiffusionJson
        {
            public int steps;
        }
#pragma warning restore CS0649
    }
}
