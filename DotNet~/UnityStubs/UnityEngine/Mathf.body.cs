using System;

namespace UnityEngine
{
    public partial struct Mathf
    {
        public static float Min(float a, float b) => throw new NotSupportedException();
        public static float Max(float a, float b) => throw new NotSupportedException();
    }
}
