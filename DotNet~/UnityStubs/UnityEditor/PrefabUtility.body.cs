using System;

namespace UnityEditor
{
    public sealed partial class PrefabUtility
    {
        public static UnityEngine.Object InstantiatePrefab(UnityEngine.Object assetComponentOrGameObject) => throw new NotSupportedException();
        public static void RecordPrefabInstancePropertyModifications(UnityEngine.Object targetObject) => throw new NotSupportedException();
    }
}
