using System.IO;
using EgoMDM.Core;
using EgoMDM.Onnx;

namespace EgoMDM.Cli
{
    /// <summary>Opens the model folder of --model (default: the bundled one), turning refusals into exit code 3.</summary>
    public static class ModelLoader
    {
        const string Holds = "a model folder holds egomdm.json, egomdm_encoder.onnx and egomdm_denoiser.onnx (the bundled one is Runtime/Models)";

        /// <summary>The folder --model names, or the bundled one.</summary>
        public static string FolderOf(string folder) => string.IsNullOrEmpty(folder) ? PackageLocator.DefaultModelFolder() : folder;

        public static OnnxMotionModel Load(string folder)
        {
            string dir = FolderOf(folder);
            if (File.Exists(dir))
            {
                string parent = Path.GetDirectoryName(Path.GetFullPath(dir));
                string hint = Path.GetFileName(dir) == ModelManifest.FileName || dir.EndsWith(".onnx", System.StringComparison.OrdinalIgnoreCase)
                    ? $" Pass its folder: --model {parent}"
                    : "";
                throw CliError.Model($"model error: {dir} is a file, not a model folder; {Holds}.{hint}");
            }
            if (!string.IsNullOrEmpty(folder) && !Directory.Exists(dir))
                throw CliError.Model($"model error: {dir}: no such folder; {Holds}.");
            try
            {
                return OnnxMotionModel.Load(dir);
            }
            catch (ModelLoadException e)
            {
                string hint = string.IsNullOrEmpty(folder)
                    ? " Pass --model DIR, or export one: cd Training~ && python3 -m egomdm_train.export --run runs/NAME --out ../Runtime/Models"
                    : "";
                throw CliError.Model("model error: " + e.Message + hint);
            }
            catch (IOException e)
            {
                throw CliError.Model($"model error: cannot read {dir}: {e.Message}");
            }
        }
    }
}
