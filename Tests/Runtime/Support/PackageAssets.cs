using System.IO;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>The package's own files the play-mode tests need: the body prefab (with its serialized model references) and the bundled sessions.</summary>
    static class PackageAssets
    {
        public const string PackageRoot = "Packages/com.egomdm.body";
        public const string BodyPrefabPath = PackageRoot + "/Runtime/Prefabs/EgoMDM Body.prefab";
        public const string SessionsFolder = PackageRoot + "/Samples~/HeadlessDemo/Sessions";

        /// <summary>The body prefab; play-mode tests run in the editor, where the asset database has it (null in a player).</summary>
        public static GameObject LoadBodyPrefab()
        {
#if UNITY_EDITOR
            return UnityEditor.AssetDatabase.LoadAssetAtPath<GameObject>(BodyPrefabPath);
#else
            return null;
#endif
        }

        /// <summary>
        /// A bundled session, read by the core's reader. Samples~ is hidden from the asset database, so it is read from
        /// disk: Unity resolves a "Packages/..." path to the package's folder.
        /// </summary>
        public static Session LoadSession(string fileName)
        {
            string path = Path.GetFullPath(Path.Combine(SessionsFolder, fileName));
            return SessionReader.ReadFile(path).Session;
        }
    }
}
