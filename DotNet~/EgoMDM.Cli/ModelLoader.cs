using System.IO;
using EgoMDM.Onnx;

namespace EgoMDM.Cli
{
    /// <summary>Opens the model folder of --model (default: the bundled one), turning refusals into exit code 3.</summary>
    public static class ModelLoader
    {
        public static OnnxMotionModel Load(string folder)
        {
            string dir = string.IsNullOrEmpty(folder) ? PackageLocator.DefaultModelFolder() : folder;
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
