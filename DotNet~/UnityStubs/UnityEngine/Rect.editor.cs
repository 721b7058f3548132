namespace UnityEngine
{
    public partial struct Rect
    {
        public Rect(float x, float y, float width, float height) => throw null;
        public float x { get => throw null; set { } }
        public float y { get => throw null; set { } }
        public float width { get => throw null; set { } }
        public float height { get => throw null; set { } }
    }
}
