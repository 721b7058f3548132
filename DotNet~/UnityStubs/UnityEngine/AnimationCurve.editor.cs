namespace UnityEngine
{
    public partial class AnimationCurve
    {
        public AnimationCurve(params Keyframe[] keys) { }
    }
}
