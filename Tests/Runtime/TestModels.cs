using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using NUnit.Framework;
using UnityEngine;
#if EGOMDM_INFERENCE_ENGINE
using Unity.InferenceEngine;
#else
using Unity.Sentis;
#endif

namespace EgoMDM.Tests.Runtime
{
    /// <summary>The bundled model and golden vectors, loaded in the editor (the tests need the package's assets).</summary>
    static class TestModels
    {
        public const string PackagePath = "Packages/com.egomdm.body/";

        public static ModelAsset Encoder => Load<ModelAsset>("Runtime/Models/egomdm_encoder.onnx");
        public static ModelAsset Denoiser => Load<ModelAsset>("Runtime/Models/egomdm_denoiser.onnx");
        public static TextAsset Manifest => Load<TextAsset>("Runtime/Models/egomdm.json");

        static T Load<T>(string path) where T : UnityEngine.Object
        {
#if UNITY_EDITOR
            T asset = UnityEditor.AssetDatabase.LoadAssetAtPath<T>(PackagePath + path);
            if (asset == null) Assert.Fail("the package asset " + PackagePath + path + " did not load as " + typeof(T).Name);
            return asset;
#else
            Assert.Ignore("the bundled model is loaded through the AssetDatabase: run these tests in the editor");
            return null;
#endif
        }

        /// <summary>Tests/Golden/model.txt as name -> floats (the lines are "name: v v v").</summary>
        public static Dictionary<string, float[]> Golden(string name)
        {
            string path = Path.GetFullPath(PackagePath + "Tests/Golden/" + name);
            if (!File.Exists(path)) Assert.Fail("golden file missing: " + path);
            var values = new Dictionary<string, float[]>(StringComparer.Ordinal);
            foreach (string line in File.ReadAllLines(path))
            {
                if (line.Length == 0 || line[0] == '#') continue;
                int colon = line.IndexOf(':');
                if (colon <= 0) continue;
                string[] parts = line.Substring(colon + 1).Split(new[] { ' ' }, StringSplitOptions.RemoveEmptyEntries);
                var floats = new float[parts.Length];
                for (int i = 0; i < parts.Length; i++) floats[i] = float.Parse(parts[i], CultureInfo.InvariantCulture);
                values[line.Substring(0, colon)] = floats;
            }
            return values;
        }
    }
}
