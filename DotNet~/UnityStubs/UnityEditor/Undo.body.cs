using System;

namespace UnityEditor
{
    public partial class Undo
    {
        public static void RegisterCreatedObjectUndo(UnityEngine.Object objectToUndo, string name) => throw new NotSupportedException();
        public static void RecordObject(UnityEngine.Object objectToUndo, string name) => throw new NotSupportedException();
    }
}
