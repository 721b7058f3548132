namespace Unity.Collections
{
    public enum Allocator
    {
        Persistent = 4,
    }
}
