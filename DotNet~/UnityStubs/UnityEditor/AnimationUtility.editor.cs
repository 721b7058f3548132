namespace UnityEditor
{
    public partial class AnimationUtility
    {
        public static void SetEditorCurve(UnityEngine.AnimationClip clip, EditorCurveBinding binding, UnityEngine.AnimationCurve curve) { }
        public static EditorCurveBinding[] GetCurveBindings(UnityEngine.AnimationClip clip) => throw null;
    }
}
