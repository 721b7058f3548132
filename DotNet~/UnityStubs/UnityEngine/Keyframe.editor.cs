namespace UnityEngine
{
    public partial struct Keyframe
    {
        public Keyframe(float time, float value, float inTangent, float outTangent) => throw null;
        public float time { get => throw null; set { } }
        public float value { get => throw null; set { } }
    }
}
