namespace UnityEngine
{
    public partial class Motion : Object
    {
        protected Motion() { }
    }

    public sealed partial class AnimationClip : Motion
    {
        public AnimationClip() { }
        public float frameRate { get => throw null; set { } }
    }
}
