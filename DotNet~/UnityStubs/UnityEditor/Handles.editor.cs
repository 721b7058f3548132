using UnityEngine;

namespace UnityEditor
{
    public sealed partial class Handles
    {
        public static Color color { get => throw null; set { } }
        public static void DrawLine(Vector3 p1, Vector3 p2) { }
        public static void DrawWireDisc(Vector3 center, Vector3 normal, float radius) { }
        public static void DrawWireCube(Vector3 center, Vector3 size) { }
        public static void Label(Vector3 position, string text) { }
    }
}
