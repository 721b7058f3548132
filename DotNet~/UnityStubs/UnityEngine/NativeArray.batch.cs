// Compile-only stand-in (UnityEngine.CoreModule): the view the batched Sentis backend uploads its padded rows
// through. Nothing runs it.
namespace Unity.Collections
{
    public partial struct NativeArray<T> : System.IDisposable where T : struct
    {
        public NativeArray<T> GetSubArray(int start, int length) => throw null;
    }
}
