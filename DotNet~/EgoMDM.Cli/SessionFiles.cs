using System;
using System.Collections.Generic;
using System.IO;
using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>Session paths from the command line (files, or folders searched for *.egosession) and their reading.</summary>
    public static class SessionFiles
    {
        public const string Extension = ".egosession";

        public static List<string> Expand(IEnumerable<string> paths)
        {
            var files = new List<string>();
            foreach (string p in paths)
            {
                if (File.Exists(p)) { files.Add(p); continue; }
                if (Directory.Exists(p))
                {
                    var found = new List<string>(Directory.GetFiles(p, "*" + Extension, SearchOption.AllDirectories));
                    found.Sort(StringComparer.Ordinal);
                    if (found.Count == 0) throw CliError.Input($"{p}: no {Extension} files in this folder.");
                    files.AddRange(found);
                    continue;
                }
                throw CliError.Input($"{p}: no such file or folder.");
            }
            return files;
        }

        public static SessionReadResult Read(string path)
        {
            try
            {
                return SessionReader.ReadFile(path);
            }
            catch (SessionFormatException e)
            {
                throw CliError.Input($"{path}: not a readable session ({e.Message}); record one with the Unity recorder or make one with: cd Training~ && python3 -m egomdm_train.make_sessions --bvh FILE.bvh --out DIR");
            }
            catch (IOException e)
            {
                throw CliError.Input($"{path}: cannot read ({e.Message}).");
            }
            catch (UnauthorizedAccessException e)
            {
                throw CliError.Input($"{path}: cannot read ({e.Message}).");
            }
        }

        public static string NameOf(string path) => Path.GetFileNameWithoutExtension(path);
    }
}
