// Compile-only stand-ins for the engine's native containers (UnityEngine.CoreModule), the members the inference
// backend and the decode job use. Nothing runs them.
namespace Unity.Collections
{
    public partial struct NativeArray<T> : System.IDisposable where T : struct
    {
        public NativeArray(int length, Allocator allocator, NativeArrayOptions options = NativeArrayOptions.ClearMemory) { }
        public bool IsCreated => throw null;
        public int Length => throw null;
        public System.Span<T> AsSpan() => throw null;
        public System.ReadOnlySpan<T> AsReadOnlySpan() => throw null;
        public void Dispose() { }
    }
}
