using System.Collections.Generic;

namespace EgoMDM.Package.Tests
{
    /// <summary>The Unity assemblies an asmdef may reference, each stubbed by DotNet~/UnityStubs/&lt;Name&gt;/, and
    /// the package that ships it (null: the engine itself). UnityStubTests checks this table against the mirrored
    /// packages' own asmdefs.</summary>
    public static class UnityAssemblies
    {
        public static readonly Dictionary<string, string> Package = new Dictionary<string, string>
        {
            ["UnityEngine"] = null,
            ["UnityEditor"] = null,
            ["Unity.Burst"] = "com.unity.burst",
            ["Unity.Collections"] = "com.unity.collections",
            ["Unity.Mathematics"] = "com.unity.mathematics",
            ["Unity.Sentis"] = "com.unity.sentis",
            ["Unity.InferenceEngine"] = "com.unity.ai.inference",
            ["Unity.InputSystem"] = "com.unity.inputsystem",
            ["Unity.InputSystem.TestFramework"] = "com.unity.inputsystem",
            ["Unity.XR.CoreUtils"] = "com.unity.xr.core-utils",
            ["Unity.XR.OpenXR"] = "com.unity.xr.openxr",
            ["UnityEngine.TestRunner"] = "com.unity.test-framework",
            ["UnityEditor.TestRunner"] = "com.unity.test-framework",
        };

        /// <summary>Packages that cannot be installed together: Inference Engine is Sentis renamed (same types,
        /// same native plugins), so a project has one or the other.</summary>
        public static readonly Dictionary<string, string[]> Excludes = new Dictionary<string, string[]>
        {
            ["com.unity.ai.inference"] = new[] { "com.unity.sentis" },
            ["com.unity.sentis"] = new[] { "com.unity.ai.inference" },
        };

        public static string StubProject(string assembly) => "UnityStubs/" + assembly + "/" + assembly + ".csproj";
    }
}
