using System.IO;
using System.Text.Json;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// The core's JSON reader against an independent one: the bundled egomdm.json read by <see cref="ModelManifest"/>
    /// and by System.Text.Json (dotnet only; Unity lacks it), every field compared.
    /// </summary>
    public class BundledManifestTests
    {
        [Test]
        public void EveryFieldMatchesSystemTextJson()
        {
            string path = Path.Combine(BundledModel.ModelFolder(), ModelManifest.FileName);
            string text = File.ReadAllText(path);
            ModelManifest m = ModelManifest.Parse(text, path);
            using JsonDocument doc = JsonDocument.Parse(text);
            JsonElement r = doc.RootElement;

            Assert.AreEqual(r.GetProperty("format").GetString(), m.Format);
            Assert.AreEqual(r.GetProperty("version").ValueKind == JsonValueKind.String
                ? r.GetProperty("version").GetString() : r.GetProperty("version").GetRawText(), m.Version);
            Assert.AreEqual(r.GetProperty("mode").GetString(), m.Mode == MotionModelMode.Diffusion ? "diffusion" : "regression");
            Assert.AreEqual(r.GetProperty("cond_dim").GetInt32(), m.ConditionSize);
            Assert.AreEqual(r.GetProperty("x_dim").GetInt32(), m.SampleSize);
            Assert.AreEqual(r.GetProperty("hidden").GetInt32(), m.StateSize);
            Assert.AreEqual(r.GetProperty("ctx_dim").GetInt32(), m.ContextSize);
            Assert.AreEqual(r.GetProperty("fps").GetInt32(), m.Fps);
            Assert.AreEqual(r.GetProperty("diffusion").GetProperty("schedule").GetString(), m.Schedule);
            Assert.AreEqual(r.GetProperty("diffusion").GetProperty("steps").GetInt32(), m.TrainingSteps);
            Assert.AreEqual(r.GetProperty("default_sampling_steps").GetInt32(), m.DefaultSamplingSteps);
            JsonElement mean = r.GetProperty("x_mean"), std = r.GetProperty("x_std");
            Assert.AreEqual(mean.GetArrayLength(), m.SampleMean.Length);
            Assert.AreEqual(std.GetArrayLength(), m.SampleStd.Length);
            for (int i = 0; i < m.SampleMean.Length; i++)
            {
                Assert.AreEqual((float)mean[i].GetDouble(), m.SampleMean[i], "x_mean " + i);
                Assert.AreEqual((float)std[i].GetDouble(), m.SampleStd[i], "x_std " + i);
            }
            JsonElement files = r.GetProperty("files");
            Assert.AreEqual(files.GetProperty("encoder").GetProperty("name").GetString(), m.EncoderFile);
            Assert.AreEqual(files.GetProperty("denoiser").GetProperty("name").GetString(), m.DenoiserFile);
            Assert.AreEqual(files.GetProperty("encoder").GetProperty("sha256").GetString(), m.EncoderSha256);
            Assert.AreEqual(files.GetProperty("denoiser").GetProperty("sha256").GetString(), m.DenoiserSha256);
        }

        [Test]
        public void TheGenericTreeMatchesSystemTextJsonEverywhere()
        {
            // Every value of the document, not only the fields the manifest reads (operators, training, ...).
            string text = File.ReadAllText(Path.Combine(BundledModel.ModelFolder(), ModelManifest.FileName));
            using JsonDocument doc = JsonDocument.Parse(text);
            int compared = Compare(doc.RootElement, JsonReader.Parse(text), "$");
            Assert.Greater(compared, 250);
        }

        static int Compare(JsonElement e, JsonValue v, string path)
        {
            switch (e.ValueKind)
            {
                case JsonValueKind.Object:
                {
                    Assert.AreEqual(JsonKind.Object, v.Kind, path);
                    int n = 0, count = 0;
                    foreach (JsonProperty p in e.EnumerateObject())
                    {
                        Assert.AreEqual(p.Name, v.Member(n).Key, path);
                        count += Compare(p.Value, v.Member(n).Value, path + "." + p.Name);
                        n++;
                    }
                    Assert.AreEqual(n, v.Count, path);
                    return count;
                }
                case JsonValueKind.Array:
                {
                    Assert.AreEqual(JsonKind.Array, v.Kind, path);
                    Assert.AreEqual(e.GetArrayLength(), v.Count, path);
                    int count = 0;
                    for (int i = 0; i < v.Count; i++) count += Compare(e[i], v[i], path + "[" + i + "]");
                    return count;
                }
                case JsonValueKind.String: Assert.AreEqual(e.GetString(), v.AsString, path); return 1;
                case JsonValueKind.Number: Assert.AreEqual(e.GetDouble(), v.AsNumber, path); return 1;
                case JsonValueKind.True: Assert.AreEqual(JsonKind.True, v.Kind, path); return 1;
                case JsonValueKind.False: Assert.AreEqual(JsonKind.False, v.Kind, path); return 1;
                default: Assert.AreEqual(JsonKind.Null, v.Kind, path); return 1;
            }
        }
    }
}
