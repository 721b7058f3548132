using System;
using System.IO;
using EgoMDM.Core;
using UnityEditor;
using UnityEngine;

namespace EgoMDM.Tests.Editor.Tools
{
    /// <summary>The package's sample sessions and body prefab, and a scratch folder under Assets for imports.</summary>
    static class ToolTestFiles
    {
        public const string PrefabPath = "Packages/com.egomdm.body/Runtime/Prefabs/EgoMDM Body.prefab";
        public const string ScratchFolder = "Assets/EgoMDMToolTests";

        public static string SamplesFolder => Path.GetFullPath("Packages/com.egomdm.body/Samples~/HeadlessDemo/Sessions");

        public static string[] SampleSessions()
        {
            string[] files = Directory.GetFiles(SamplesFolder, "*" + SessionFormat.FileExtension);
            Array.Sort(files, StringComparer.Ordinal);
            return files;
        }

        public static void CreateScratch()
        {
            if (!AssetDatabase.IsValidFolder(ScratchFolder)) AssetDatabase.CreateFolder("Assets", "EgoMDMToolTests");
        }

        public static void DeleteScratch() => AssetDatabase.DeleteAsset(ScratchFolder);

        /// <summary>Writes the bytes into the scratch folder and imports them; returns the asset path.</summary>
        public static string Import(string fileName, byte[] bytes)
        {
            CreateScratch();
            string path = ScratchFolder + "/" + fileName;
            File.WriteAllBytes(path, bytes);
            AssetDatabase.ImportAsset(path);
            return path;
        }

        /// <summary>A sample session with one DEVS chunk's payload flipped.</summary>
        public static byte[] DamagedSample()
        {
            byte[] bytes = File.ReadAllBytes(SampleSessions()[0]);
            SessionChunkInfo devs = SessionReader.Read(bytes).Chunks.Find(c => c.Type == SessionFormat.TypeDevices);
            bytes[(int)devs.Offset + SessionFormat.ChunkHeaderSize + 12] ^= 0x5A;
            return bytes;
        }

        /// <summary>The body prefab in the scene (destroy it after the test).</summary>
        public static EgoMDMBody InstantiateBody()
        {
            var prefab = AssetDatabase.LoadAssetAtPath<GameObject>(PrefabPath);
            var go = (GameObject)PrefabUtility.InstantiatePrefab(prefab);
            return go.GetComponent<EgoMDMBody>();
        }
    }
}
