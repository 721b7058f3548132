namespace UnityEngine
{
    public partial class Behaviour
    {
        public bool enabled { get => throw null; set { } }
    }
}
