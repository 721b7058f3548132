using System;
using System.IO;
using EgoMDM.Core;
using UnityEditor.AssetImporters;
using UnityEngine;

namespace EgoMDM.Editor
{
    /// <summary>
    /// Imports .egosession files as <see cref="EgoSessionAsset"/>s. A damaged file imports what its intact chunks
    /// hold, with one import warning per finding; a file that is no readable session (a newer format version,
    /// another file) imports as an asset that says why, with one warning: never an import error, so the import
    /// does not fail and retry. The file is never written.
    /// </summary>
    [ScriptedImporter(Version, "egosession")]
    [HelpURL("https://github.com/egomdm/com.egomdm.body/blob/main/Documentation~/session-importer.md")]
    public sealed class EgoSessionImporter : ScriptedImporter
    {
        /// <summary>Raise when the imported asset changes, so that every session re-imports.</summary>
        public const int Version = 1;

        public override void OnImportAsset(AssetImportContext ctx)
        {
            var asset = ScriptableObject.CreateInstance<EgoSessionAsset>();
            asset.name = Path.GetFileNameWithoutExtension(ctx.assetPath);
            Import(ctx.assetPath, asset, message => ctx.LogImportWarning(message, asset));
            ctx.AddObjectToAsset("session", asset);
            ctx.SetMainObject(asset);
        }

        /// <summary>Fills the asset from the file; each warning goes to <paramref name="warn"/>. Never throws for a bad file.</summary>
        internal static void Import(string path, EgoSessionAsset asset, Action<string> warn)
        {
            byte[] bytes;
            try
            {
                bytes = File.ReadAllBytes(path);
            }
            catch (Exception e) when (e is IOException || e is UnauthorizedAccessException)
            {
                asset.SetError($"cannot read the file ({e.Message})", 0);
                warn($"{path}: {asset.error}");
                return;
            }
            if (!SessionSummary.TryRead(bytes, out SessionSummary summary, out _, out string error))
            {
                asset.SetError(error, bytes.LongLength);
                warn($"{path}: {error}. The file is kept as it is.");
                return;
            }
            asset.Fill(summary);
            foreach (string line in summary.ImportWarnings()) warn($"{path}: {line}");
        }
    }
}
