using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;

namespace EgoMDM.Tests
{
    /// <summary>
    /// Reads the golden vectors that the trainer writes (Training~/egomdm_train/golden_format.py) into Tests/Golden.
    /// Format, one entry a line: <c>key: v0 v1 v2 ...</c> (round-trip decimal numbers); '#' starts a comment.
    /// Plain text so that Unity's Test Runner and dotnet test read it without a JSON dependency.
    /// </summary>
    public sealed class GoldenFile
    {
        readonly Dictionary<string, double[]> _values = new Dictionary<string, double[]>();

        public string Path { get; }

        GoldenFile(string path) { Path = path; }

        /// <summary>Folder Tests/Golden of the package, in Unity and under dotnet test alike.</summary>
        public static string Directory
        {
            get
            {
                // Unity: the package is mounted under Packages/<name>; the working directory is the project.
                string unityPath = System.IO.Path.GetFullPath("Packages/com.egomdm.body/Tests/Golden");
                if (System.IO.Directory.Exists(unityPath)) return unityPath;
                // dotnet test: walk up from the test assembly to the package root (the folder with package.json).
                var dir = new DirectoryInfo(AppContext.BaseDirectory);
                while (dir != null)
                {
                    string candidate = System.IO.Path.Combine(dir.FullName, "Tests", "Golden");
                    if (File.Exists(System.IO.Path.Combine(dir.FullName, "package.json")) && System.IO.Directory.Exists(candidate))
                        return candidate;
                    dir = dir.Parent;
                }
                throw new DirectoryNotFoundException("Tests/Golden not found above " + AppContext.BaseDirectory);
            }
        }

        public static GoldenFile Load(string name)
        {
            string path = System.IO.Path.Combine(Directory, name);
            var file = new GoldenFile(path);
            int lineNo = 0;
            foreach (string raw in File.ReadLines(path))
            {
                lineNo++;
                string line = raw.Trim();
                if (line.Length == 0 || line[0] == '#') continue;
                int colon = line.IndexOf(':');
                if (colon <= 0) throw new FormatException($"{path}:{lineNo}: expected 'key: values'");
                string key = line.Substring(0, colon).Trim();
                string[] parts = line.Substring(colon + 1).Split(new[] { ' ', '\t' }, StringSplitOptions.RemoveEmptyEntries);
                var values = new double[parts.Length];
                for (int i = 0; i < parts.Length; i++)
                    values[i] = double.Parse(parts[i], NumberStyles.Float, CultureInfo.InvariantCulture);
                file._values[key] = values;
            }
            return file;
        }

        public bool Has(string key) => _values.ContainsKey(key);

        public double[] Get(string key)
        {
            if (!_values.TryGetValue(key, out var v))
                throw new KeyNotFoundException($"{Path}: no key '{key}'");
            return v;
        }

        public float[] GetFloats(string key)
        {
            double[] d = Get(key);
            var f = new float[d.Length];
            for (int i = 0; i < d.Length; i++) f[i] = (float)d[i];
            return f;
        }

        public double Scalar(string key) => Get(key)[0];

        public IEnumerable<string> Keys => _values.Keys;
    }
}
