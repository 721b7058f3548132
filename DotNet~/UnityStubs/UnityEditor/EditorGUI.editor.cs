namespace UnityEditor
{
    public sealed partial class EditorGUI
    {
        public static void DrawRect(UnityEngine.Rect rect, UnityEngine.Color color) { }
    }
}
