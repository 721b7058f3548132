using System;

namespace UnityEngine
{
    public partial struct Quaternion
    {
        public static Quaternion Euler(float x, float y, float z) => throw new NotSupportedException();
        public static float Angle(Quaternion a, Quaternion b) => throw new NotSupportedException();
        public static Quaternion FromToRotation(Vector3 fromDirection, Vector3 toDirection) => throw new NotSupportedException();

        public static Quaternion operator *(Quaternion lhs, Quaternion rhs) => throw new NotSupportedException();
        public static Vector3 operator *(Quaternion rotation, Vector3 point) => throw new NotSupportedException();
    }
}
