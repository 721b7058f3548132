namespace UnityEngine
{
    [System.AttributeUsage(System.AttributeTargets.Class)]
    public partial class HelpURLAttribute : System.Attribute
    {
        public HelpURLAttribute(string url) { }
    }
}
