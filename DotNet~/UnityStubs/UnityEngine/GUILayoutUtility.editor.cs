namespace UnityEngine
{
    public partial class GUILayoutUtility
    {
        public static Rect GetRect(float width, float height) => throw null;
    }
}
