using System.Runtime.InteropServices;
using EgoMDM.Core;
using NUnit.Framework;
using Unity.Mathematics;
using UnityEngine;

namespace EgoMDM.Tests.Runtime
{
    /// <summary>PlayMode: the reinterpreting conversions hold only if the engine's layouts are what we assume.</summary>
    public class UnityConversionsTests
    {
        [Test]
        public void LayoutsMatchByteForByte()
        {
            Assert.AreEqual(Marshal.SizeOf<Vector3>(), Marshal.SizeOf<Vec3>());
            Assert.AreEqual(Marshal.SizeOf<float3>(), Marshal.SizeOf<Vec3>());
            Assert.AreEqual(Marshal.SizeOf<Quaternion>(), Marshal.SizeOf<Quat>());
            Assert.AreEqual(Marshal.SizeOf<quaternion>(), Marshal.SizeOf<Quat>());
        }

        [Test]
        public void VectorsKeepTheirComponents()
        {
            var v = new Vec3(1.5f, -2.25f, 3.125f);
            Vector3 u = v.ToVector3();
            Assert.AreEqual(1.5f, u.x);
            Assert.AreEqual(-2.25f, u.y);
            Assert.AreEqual(3.125f, u.z);
            float3 m = v.ToFloat3();
            Assert.AreEqual(-2.25f, m.y);
            Assert.AreEqual(v, u.ToVec3());
            Assert.AreEqual(v, m.ToVec3());
        }

        [Test]
        public void QuaternionsKeepXyzwOrder()
        {
            var q = new Quat(0.1f, 0.2f, 0.3f, 0.9f);
            Quaternion u = q.ToQuaternion();
            Assert.AreEqual(0.1f, u.x);
            Assert.AreEqual(0.9f, u.w);
            quaternion m = q.ToMathQuaternion();
            Assert.AreEqual(0.3f, m.value.z);
            Assert.AreEqual(0.9f, m.value.w);
            Assert.AreEqual(q, u.ToQuat());
            Assert.AreEqual(q, m.ToQuat());
        }

        [Test]
        public void SpansShareMemory()
        {
            var joints = new Vec3[22];
            var asUnity = UnityConversions.AsVector3s(joints);
            Assert.AreEqual(22, asUnity.Length);
            asUnity[7] = new Vector3(4f, 5f, 6f);
            Assert.AreEqual(new Vec3(4f, 5f, 6f), joints[7]);
        }
    }
}
