namespace UnityEngine
{
    public partial class Collider : Component
    {
    }
}
