// Stand-in for com.unity.inputsystem 1.14.0 InputSystem/Utilities/InternedString.cs.
#pragma warning disable CS0660, CS0661 // the real type overrides Equals and GetHashCode; nothing here calls them
namespace UnityEngine.InputSystem.Utilities
{
    public partial struct InternedString
    {
        public static bool operator ==(InternedString a, InternedString b) => throw new System.NotSupportedException();
        public static bool operator !=(InternedString a, InternedString b) => throw new System.NotSupportedException();
    }
}
