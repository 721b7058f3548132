using System;
using System.IO;

namespace EgoMDM.Package.Tests
{
    /// <summary>Locates the package root (the folder holding package.json) from the test assembly's folder.</summary>
    public static class PackageRoot
    {
        public static string Path
        {
            get
            {
                var dir = new DirectoryInfo(AppContext.BaseDirectory);
                while (dir != null)
                {
                    string manifest = System.IO.Path.Combine(dir.FullName, "package.json");
                    if (File.Exists(manifest) && File.ReadAllText(manifest).Contains("\"com.egomdm.body\""))
                        return dir.FullName;
                    dir = dir.Parent;
                }
                throw new DirectoryNotFoundException("No package.json of com.egomdm.body above " + AppContext.BaseDirectory);
            }
        }

        /// <summary>The read-only shared material (../shared beside the package root, in CI and for developers).</summary>
        public static string Shared => System.IO.Path.GetFullPath(System.IO.Path.Combine(Path, "..", "shared"));
    }
}
