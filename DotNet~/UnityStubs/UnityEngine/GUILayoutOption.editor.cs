namespace UnityEngine
{
    public sealed partial class GUILayoutOption
    {
        GUILayoutOption() { }
    }
}
