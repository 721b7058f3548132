namespace UnityEngine
{
    public partial struct Keyframe
    {
        public Keyframe(float time, float value, float inTangent, float outTangent) => throw null;
    }
}
