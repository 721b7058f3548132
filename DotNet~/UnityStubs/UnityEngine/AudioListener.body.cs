namespace UnityEngine
{
    public sealed partial class AudioListener : Behaviour
    {
    }
}
