using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using NUnit.Framework;

namespace EgoMDM.Package.Tests
{
    /// <summary>Tools~/generate_metas.py and <see cref="MetaFileChecker"/> must agree on what Unity imports.</summary>
    public class MetaGeneratorTests
    {
        [Test]
        public void GeneratedMetasPassTheCheckerAndAreNeverRewritten()
        {
            string root = Path.Combine(Path.GetTempPath(), "egomdm-gen-" + Guid.NewGuid().ToString("N"));
            try
            {
                foreach (string rel in new[]
                         {
                             "package.json", "Third Party Notices.md", "Runtime/Core/A.cs", "Runtime/Models/m.onnx",
                             "Samples~/Demo/Sessions/s.egosession", "DotNet~/P/P.csproj", "Tools~/x.sh",
                             "Runtime/Core/bin/junk.dll", ".ci/run",
                         })
                {
                    string path = Path.Combine(root, rel);
                    Directory.CreateDirectory(Path.GetDirectoryName(path));
                    File.WriteAllText(path, "x");
                }
                string kept = "fileFormatVersion: 2\nguid: 0123456789abcdef0123456789abcdef\n";
                File.WriteAllText(Path.Combine(root, "package.json.meta"), kept);

                RunGenerator(root);
                Assert.That(MetaFileChecker.Check(root, UnityAssetListing.CandidateFiles(root)), Is.Empty);
                Assert.That(File.ReadAllText(Path.Combine(root, "package.json.meta")), Is.EqualTo(kept));
                StringAssert.Contains("MonoImporter", File.ReadAllText(Path.Combine(root, "Runtime/Core/A.cs.meta")));
                StringAssert.Contains("folderAsset: yes", File.ReadAllText(Path.Combine(root, "Runtime/Core.meta")));
                Assert.That(File.Exists(Path.Combine(root, "Samples~.meta")), Is.False);
                Assert.That(File.Exists(Path.Combine(root, "DotNet~.meta")), Is.False);
                Assert.That(File.Exists(Path.Combine(root, "Runtime/Core/bin.meta")), Is.False);

                var before = Snapshot(root);
                RunGenerator(root);
                Assert.That(Snapshot(root), Is.EqualTo(before), "a second run must change nothing");
            }
            finally
            {
                if (Directory.Exists(root)) Directory.Delete(root, true);
            }
        }

        static SortedDictionary<string, string> Snapshot(string root)
        {
            var d = new SortedDictionary<string, string>(StringComparer.Ordinal);
            foreach (string f in Directory.GetFiles(root, "*.meta", SearchOption.AllDirectories))
                d[Path.GetRelativePath(root, f)] = File.ReadAllText(f);
            return d;
        }

        static void RunGenerator(string root)
        {
            string script = Path.Combine(PackageRoot.Path, "Tools~", "generate_metas.py");
            var psi = new ProcessStartInfo("python3")
            {
                RedirectStandardOutput = true,
                RedirectStandardError = true,
                UseShellExecute = false,
            };
            psi.ArgumentList.Add(script);
            psi.ArgumentList.Add("--root");
            psi.ArgumentList.Add(root);
            using (var p = Process.Start(psi))
            {
                string output = p.StandardOutput.ReadToEnd() + p.StandardError.ReadToEnd();
                p.WaitForExit();
                Assert.That(p.ExitCode, Is.EqualTo(0), output);
            }
        }
    }
}
