using System;
using System.IO;
using EgoMDM.Tests;
using NUnit.Framework;

namespace EgoMDM.Runtime.Tests
{
    /// <summary>
    /// Where the parity tests find the exported model and its golden vectors: Runtime/Models and Tests/Golden of the
    /// package, or EGOMDM_MODEL_DIR / EGOMDM_GOLDEN_DIR (a fresh `export --random --out X --golden Y`). A missing model
    /// or golden file fails the test: the package ships both, so their absence is a broken package, not a skip.
    /// </summary>
    static class BundledModel
    {
        public static string PackageRoot => Path.GetFullPath(Path.Combine(GoldenFile.Directory, "..", ".."));

        /// <summary>The HeadlessDemo sample's recorded sessions.</summary>
        public static string SampleSessions => Path.Combine(PackageRoot, "Samples~", "HeadlessDemo", "Sessions");

        public static string ModelFolder()
        {
            string dir = Environment.GetEnvironmentVariable("EGOMDM_MODEL_DIR");
            if (string.IsNullOrEmpty(dir)) dir = Path.Combine(PackageRoot, "Runtime", "Models");
            if (!File.Exists(Path.Combine(dir, "egomdm.json"))) Assert.Fail("no exported model in " + dir + " (run Training~ export)");
            return dir;
        }

        public static GoldenFile Golden(string name)
        {
            string dir = Environment.GetEnvironmentVariable("EGOMDM_GOLDEN_DIR");
            if (string.IsNullOrEmpty(dir)) dir = GoldenFile.Directory;
            string path = Path.Combine(dir, name);
            if (!File.Exists(path)) Assert.Fail("golden file " + path + " missing (run Training~ export)");
            return GoldenFile.Load(path);
        }
    }
}
