using System;

namespace UnityEditor
{
    public sealed partial class AssetDatabase
    {
        public static T LoadAssetAtPath<T>(string assetPath) where T : UnityEngine.Object => throw new NotSupportedException();
        public static string GetAssetPath(UnityEngine.Object assetObject) => throw new NotSupportedException();
    }
}
