namespace UnityEngine
{
    [System.AttributeUsage(System.AttributeTargets.Class)]
    public sealed partial class HelpURLAttribute : System.Attribute
    {
        public HelpURLAttribute(string url) { }
    }
}
