using System;

namespace UnityEditor
{
    public partial class AssetImporter : UnityEngine.Object
    {
    }
}

namespace UnityEditor.AssetImporters
{
    public abstract partial class ScriptedImporter : AssetImporter
    {
        public abstract void OnImportAsset(AssetImportContext ctx);
    }

    [AttributeUsage(AttributeTargets.Class, Inherited = false)]
    public partial class ScriptedImporterAttribute : Attribute
    {
        public ScriptedImporterAttribute(int version, string ext) { }
    }
}
