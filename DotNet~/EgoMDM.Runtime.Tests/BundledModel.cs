using System;
using System.IO;
using EgoMDM.Tests;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Where the parity tests find the exported model and its golden vectors: Runtime/Models and Tests/Golden of the
    /// package, or EGOMDM_MODEL_DIR / EGOMDM_GOLDEN_DIR (a fresh `export --random --out X --golden Y`). The tests are
    /// ignored, not failed, until both exist, so the suite is green before the trained model lands.
    /// </summary>
    static class BundledModel
    {
        public static string PackageRoot => Path.GetFullPath(Path.Combine(GoldenFile.Directory, "..", ".."));

        public static string ModelFolderOrIgnore()
        {
            string dir = Environment.GetEnvironmentVariable("EGOMDM_MODEL_DIR");
            if (string.IsNullOrEmpty(dir)) dir = Path.Combine(PackageRoot, "Runtime", "Models");
            if (!File.Exists(Path.Combine(dir, "egomdm.json"))) Assert.Ignore("no exported model in " + dir + " yet");
            return dir;
        }

        public static GoldenFile GoldenOrIgnore(string name)
        {
            string dir = Environment.GetEnvironmentVariable("EGOMDM_GOLDEN_DIR");
            if (string.IsNullOrEmpty(dir)) dir = GoldenFile.Directory;
            string path = Path.Combine(dir, name);
            if (!File.Exists(path)) Assert.Ignore("golden file " + path + " not written yet");
            return GoldenFile.Load(path);
        }
    }
}
