using System;

namespace UnityEngine
{
    public partial struct Vector3
    {
        public static Vector3 zero => throw new NotSupportedException();
        public static Vector3 one => throw new NotSupportedException();
        public static Vector3 up => throw new NotSupportedException();
        public static Vector3 forward => throw new NotSupportedException();
        public float magnitude => throw new NotSupportedException();
        public Vector3 normalized => throw new NotSupportedException();

        public static Vector3 Scale(Vector3 a, Vector3 b) => throw new NotSupportedException();

        public static Vector3 operator +(Vector3 a, Vector3 b) => throw new NotSupportedException();
        public static Vector3 operator -(Vector3 a, Vector3 b) => throw new NotSupportedException();
        public static Vector3 operator *(Vector3 a, float d) => throw new NotSupportedException();
        public static Vector3 operator *(float d, Vector3 a) => throw new NotSupportedException();
    }
}
