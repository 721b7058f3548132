using System.IO;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Loads a golden file that the trainer may not have written yet: the test is ignored (not failed) until the
    /// file lands, so the suite stays green while the Python side catches up, and checks it from then on.
    /// </summary>
    public static class OptionalGolden
    {
        public static GoldenFile LoadOrIgnore(string name)
        {
            string path;
            try { path = Path.Combine(GoldenFile.Directory, name); }
            catch (DirectoryNotFoundException) { path = null; }
            if (path == null || !File.Exists(path)) Assert.Ignore("Golden file Tests/Golden/" + name + " not written yet");
            return GoldenFile.Load(name);
        }
    }
}
