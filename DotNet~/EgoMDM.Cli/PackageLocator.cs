using System;
using System.IO;

namespace EgoMDM.Cli
{
    /// <summary>
    /// Finds the bundled model and sample sessions: beside the tool (packed into it), or in the package checkout
    /// (the folder with package.json above the working directory or the binary), so `dotnet run` and an installed
    /// tool both work without options.
    /// </summary>
    public static class PackageLocator
    {
        public static string PackageRoot()
        {
            foreach (string start in new[] { Directory.GetCurrentDirectory(), AppContext.BaseDirectory })
            {
                var dir = new DirectoryInfo(start);
                while (dir != null)
                {
                    string manifest = Path.Combine(dir.FullName, "package.json");
                    if (File.Exists(manifest) && File.ReadAllText(manifest).Contains("\"com.egomdm.body\""))
                        return dir.FullName;
                    dir = dir.Parent;
                }
            }
            return null;
        }

        public static string DefaultModelFolder()
        {
            string packed = Path.Combine(AppContext.BaseDirectory, "models");
            if (File.Exists(Path.Combine(packed, "egomdm.json"))) return packed;
            string root = PackageRoot();
            return root == null ? packed : Path.Combine(root, "Runtime", "Models");
        }

        public static string DefaultSessionsFolder()
        {
            string packed = Path.Combine(AppContext.BaseDirectory, "sessions");
            if (Directory.Exists(packed)) return packed;
            string root = PackageRoot();
            return root == null ? packed : Path.Combine(root, "Samples~", "HeadlessDemo", "Sessions");
        }
    }
}
