// Compile-only stand-in (signature as in com.unity.sentis@2.1.3 and com.unity.ai.inference@2.2.1, whose APIs are the
// same for what EgoMDM uses): one source, compiled as Unity.Sentis here and as Unity.InferenceEngine by
// ../Unity.InferenceEngine/UnityStubs.InferenceEngine.csproj. Nothing runs it.
#if UNITY_STUBS_INFERENCE_ENGINE
namespace Unity.InferenceEngine
#else
namespace Unity.Sentis
#endif
{
    public partial class ModelAsset : UnityEngine.ScriptableObject
    {
    }
}
