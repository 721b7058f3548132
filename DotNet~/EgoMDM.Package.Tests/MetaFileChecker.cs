using System;
using System.Collections.Generic;
using System.IO;
using System.Text.RegularExpressions;

namespace EgoMDM.Package.Tests
{
    /// <summary>
    /// Finds what would make Unity re-create, reject or mix up .meta files: an asset without one (Unity would invent a
    /// GUID on each machine and break references), a .meta without its asset, two assets sharing a GUID, a GUID that
    /// is not 32 lowercase hex digits, a folder .meta without <c>folderAsset: yes</c>.
    /// </summary>
    public static class MetaFileChecker
    {
        static readonly Regex GuidLine = new Regex(@"^guid:\s*(\S*)\s*$", RegexOptions.Multiline);
        static readonly Regex ValidGuid = new Regex("^[0-9a-f]{32}$");

        public static List<string> Check(string root, IEnumerable<string> candidateFiles)
        {
            UnityAssetListing.Split(candidateFiles, out var assets, out var metas);
            var problems = new List<string>();
            var guidOwners = new Dictionary<string, string>(StringComparer.Ordinal);

            foreach (var asset in assets)
                if (!metas.Contains(asset.Key + ".meta"))
                    problems.Add("missing: " + asset.Key + ".meta");

            foreach (string meta in metas)
            {
                string assetPath = meta.Substring(0, meta.Length - ".meta".Length);
                if (!assets.TryGetValue(assetPath, out bool isFolder))
                {
                    problems.Add("orphaned: " + meta + " (no asset " + assetPath + ")");
                    continue;
                }
                string text = File.ReadAllText(Path.Combine(root, meta));
                if (!text.StartsWith("fileFormatVersion: 2", StringComparison.Ordinal))
                    problems.Add("malformed: " + meta + " does not start with 'fileFormatVersion: 2'");
                var matches = GuidLine.Matches(text);
                if (matches.Count != 1)
                {
                    problems.Add("malformed: " + meta + " has " + matches.Count + " guid lines");
                    continue;
                }
                string guid = matches[0].Groups[1].Value;
                if (!ValidGuid.IsMatch(guid))
                    problems.Add("malformed: " + meta + " guid '" + guid + "' is not 32 lowercase hex digits");
                else if (guidOwners.TryGetValue(guid, out string other))
                    problems.Add("duplicated: guid " + guid + " in " + other + " and " + meta);
                else
                    guidOwners[guid] = meta;
                if (isFolder && !Regex.IsMatch(text, @"^folderAsset:\s*yes\s*$", RegexOptions.Multiline))
                    problems.Add("malformed: " + meta + " belongs to a folder but lacks 'folderAsset: yes'");
            }
            return problems;
        }
    }
}
