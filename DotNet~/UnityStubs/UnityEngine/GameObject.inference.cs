namespace UnityEngine
{
    public sealed partial class GameObject
    {
        public void SetActive(bool value) { }
    }
}
