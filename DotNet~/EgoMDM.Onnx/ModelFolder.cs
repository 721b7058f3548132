using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Onnx
{
    /// <summary>
    /// Reads a model folder's egomdm.json with the core's <see cref="ModelManifest"/> (the parser Unity uses too),
    /// turning its refusal into a <see cref="ModelLoadException"/> with the same message.
    /// </summary>
    public static class ModelFolder
    {
        public static ModelManifest ReadManifest(string folder)
        {
            string path = Path.Combine(folder, ModelManifest.FileName);
            if (!File.Exists(path))
                throw new ModelLoadException($"{path} not found: a model folder holds {ModelManifest.FileName}, egomdm_encoder.onnx and egomdm_denoiser.onnx (the bundled one is Runtime/Models).");
            string text = File.ReadAllText(path);
            try
            {
                return ModelManifest.Parse(text, path);
            }
            catch (ModelManifestException e)
            {
                throw new ModelLoadException(e.Message, e);
            }
        }
    }
}
