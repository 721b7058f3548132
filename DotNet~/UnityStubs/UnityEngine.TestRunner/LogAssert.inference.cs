// Compile-only stand-in for com.unity.test-framework's LogAssert (the members the EgoMDMBody tests use).
namespace UnityEngine.TestTools
{
    public static partial class LogAssert
    {
        public static void Expect(LogType type, System.Text.RegularExpressions.Regex message) { }
        public static void NoUnexpectedReceived() { }
        public static bool ignoreFailingMessages { get => false; set { } }
    }
}
