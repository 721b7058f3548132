// Stand-ins for Unity.Mathematics (com.unity.mathematics): checked against its sources in shared/unity-packages.
namespace Unity.Mathematics
{
    public partial struct float3
    {
        public float x;
        public float y;
        public float z;

        public float3(float x, float y, float z) { this.x = x; this.y = y; this.z = z; }
    }

    public partial struct float4
    {
        public float x;
        public float y;
        public float z;
        public float w;

        public float4(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }
    }

    public partial struct quaternion
    {
        public float4 value;

        public quaternion(float x, float y, float z, float w) { value = new float4(x, y, z, w); }
    }
}
