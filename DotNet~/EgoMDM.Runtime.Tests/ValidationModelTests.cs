using System.IO;
using System.Text.Json;
using EgoMDM.Core;
using EgoMDM.Onnx;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The validation model (Training~/models/egomdm-v7: trained without the held-out styles, the evidence for the
    /// recipe) stays loadable beside the bundled release model, so its card's figures can be measured again
    /// (Tools~/model_figures.sh). The two must be different runs of one recipe and one size.
    /// </summary>
    public class ValidationModelTests
    {
        static string ValidationFolder => Path.Combine(BundledModel.PackageRoot, "Training~", "models", "egomdm-v7");

        static JsonElement Training(string folder, out long parameters)
        {
            using JsonDocument doc = JsonDocument.Parse(File.ReadAllText(Path.Combine(folder, ModelManifest.FileName)));
            parameters = doc.RootElement.GetProperty("parameters").GetInt64();
            return doc.RootElement.GetProperty("training").Clone();
        }

        [Test]
        public void LoadsWithItsHashesAndIsTheValidationRun()
        {
            using var model = OnnxMotionModel.Load(ValidationFolder); // refuses graphs whose SHA-256 differ from egomdm.json
            Assert.AreEqual("egomdm-v7", Training(ValidationFolder, out _).GetProperty("run").GetString());
            Assert.IsTrue(File.Exists(Path.Combine(ValidationFolder, "MODEL_CARD.md")), "every model file ships with its card");
        }

        [Test]
        public void TheBundledModelIsAnotherRunOfTheSameSize()
        {
            JsonElement validation = Training(ValidationFolder, out long validationParameters);
            JsonElement release = Training(BundledModel.ModelFolder(), out long releaseParameters);
            Assert.AreNotEqual(validation.GetProperty("run").GetString(), release.GetProperty("run").GetString());
            Assert.AreEqual(validationParameters, releaseParameters, "the release model keeps the validation model's size and speed budget");
            using var a = OnnxMotionModel.Load(ValidationFolder);
            using var b = OnnxMotionModel.Load(BundledModel.ModelFolder());
            var cond = new float[a.InputSize];
            for (int i = 0; i < cond.Length; i++) cond[i] = 0.1f * ((i % 7) - 3);
            var h = new float[a.StateSize];
            float[] ctxA = new float[a.ContextSize], ctxB = new float[b.ContextSize];
            float[] hA = new float[a.StateSize], hB = new float[b.StateSize];
            a.Step(cond, h, hA, ctxA);
            b.Step(cond, h, hB, ctxB);
            double diff = 0;
            for (int i = 0; i < ctxA.Length; i++) diff += System.Math.Abs(ctxA[i] - ctxB[i]);
            Assert.Greater(diff / ctxA.Length, 1e-3, "the two folders hold different weights");
        }
    }
}
