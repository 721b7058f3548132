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

        /// <summary>
        /// The read-only shared material: <c>$EGOMDM_SHARED</c> if set, else the nearest <c>shared/</c> beside the
        /// package root or one of its ancestors (CI and developers have it at <c>../shared</c>).
        /// </summary>
        public static string Shared
        {
            get
            {
                string fromEnv = Environment.GetEnvironmentVariable("EGOMDM_SHARED");
                if (!string.IsNullOrEmpty(fromEnv)) return System.IO.Path.GetFullPath(fromEnv);
                for (var dir = new DirectoryInfo(Path).Parent; dir != null; dir = dir.Parent)
                {
                    string candidate = System.IO.Path.Combine(dir.FullName, "shared");
                    if (Directory.Exists(System.IO.Path.Combine(candidate, "unity-api"))) return candidate;
                }
                return System.IO.Path.GetFullPath(System.IO.Path.Combine(Path, "..", "shared"));
            }
        }
    }
}
