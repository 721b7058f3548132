namespace UnityEngine
{
    public partial class TextAsset : Object
    {
        public TextAsset(string text) { }
        public string text => throw null;
    }
}
