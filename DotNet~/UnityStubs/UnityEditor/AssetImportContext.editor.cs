namespace UnityEditor.AssetImporters
{
    public partial class AssetImportContext
    {
        AssetImportContext() { }
        public string assetPath => throw null;
        public void AddObjectToAsset(string identifier, UnityEngine.Object obj) { }
        public void SetMainObject(UnityEngine.Object obj) { }
        public void LogImportWarning(string msg, UnityEngine.Object obj = null) { }
    }
}
