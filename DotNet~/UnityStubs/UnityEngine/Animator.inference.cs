namespace UnityEngine
{
    public partial class Animator : Behaviour
    {
    }
}
