namespace UnityEditor
{
    public partial class SceneView : EditorWindow
    {
        public static void RepaintAll() { }
    }
}
