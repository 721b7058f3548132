namespace UnityEditor
{
    public sealed partial class AssetDatabase
    {
        public static void CreateAsset(UnityEngine.Object asset, string path) { }
        public static string GenerateUniqueAssetPath(string path) => throw null;
        public static void ImportAsset(string path) { }
        public static bool DeleteAsset(string path) => throw null;
        public static bool IsValidFolder(string path) => throw null;
        public static string CreateFolder(string parentFolder, string newFolderName) => throw null;
    }
}
