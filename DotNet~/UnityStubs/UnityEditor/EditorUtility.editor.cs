namespace UnityEditor
{
    public sealed partial class EditorUtility
    {
        public static bool DisplayCancelableProgressBar(string title, string info, float progress) => throw null;
        public static void ClearProgressBar() { }
        public static string SaveFilePanel(string title, string directory, string defaultName, string extension) => throw null;
        public static string SaveFilePanelInProject(string title, string defaultName, string extension, string message) => throw null;
        public static string OpenFolderPanel(string title, string folder, string defaultName) => throw null;
        public static void SetDirty(UnityEngine.Object target) { }
    }
}
