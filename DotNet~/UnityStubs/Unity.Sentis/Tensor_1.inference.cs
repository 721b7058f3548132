// Compile-only stand-in (signature as in com.unity.sentis@2.1.3 and com.unity.ai.inference@2.2.1, whose APIs are the
// same for what EgoMDM uses): one source, compiled as Unity.Sentis here and as Unity.InferenceEngine by
// ../Unity.InferenceEngine/UnityStubs.InferenceEngine.csproj. Nothing runs it.
#if UNITY_STUBS_INFERENCE_ENGINE
namespace Unity.InferenceEngine
#else
namespace Unity.Sentis
#endif
{
    public partial class Tensor<T> : Tensor where T : unmanaged
    {
        public Tensor(TensorShape shape, bool clearOnInit = true) { }
        public void Upload(Unity.Collections.NativeArray<T> srcData) { }
        public System.ReadOnlySpan<T> AsReadOnlySpan() => throw null;
        public Unity.Collections.NativeArray<T> DownloadToNativeArray() => throw null;
    }
}
