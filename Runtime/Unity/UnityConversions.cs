using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using EgoMDM.Core;
using Unity.Collections.LowLevel.Unsafe;
using Unity.Mathematics;
using UnityEngine;

namespace EgoMDM
{
    /// <summary>
    /// Conversions between the core's <see cref="Vec3"/>/<see cref="Quat"/> and Unity's <see cref="Vector3"/>,
    /// <see cref="Quaternion"/> and Mathematics' <see cref="float3"/>, <see cref="quaternion"/>. All of them store
    /// x, y, z(, w) floats in that order, so a conversion is a reinterpretation: no arithmetic, no copy of arrays,
    /// usable from Burst. The quaternion conventions agree too (xyzw, Hamilton, Unity's left-handed axes).
    /// </summary>
    public static class UnityConversions
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vector3 ToVector3(this Vec3 v) => UnsafeUtility.As<Vec3, Vector3>(ref v);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 ToVec3(this Vector3 v) => UnsafeUtility.As<Vector3, Vec3>(ref v);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static float3 ToFloat3(this Vec3 v) => UnsafeUtility.As<Vec3, float3>(ref v);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Vec3 ToVec3(this float3 v) => UnsafeUtility.As<float3, Vec3>(ref v);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quaternion ToQuaternion(this Quat q) => UnsafeUtility.As<Quat, Quaternion>(ref q);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat ToQuat(this Quaternion q) => UnsafeUtility.As<Quaternion, Quat>(ref q);

        /// <summary>To Mathematics' <c>quaternion</c> (whose single field is a float4 holding x, y, z, w).</summary>
        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static quaternion ToMathQuaternion(this Quat q) => UnsafeUtility.As<Quat, quaternion>(ref q);

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public static Quat ToQuat(this quaternion q) => UnsafeUtility.As<quaternion, Quat>(ref q);

        /// <summary>The same memory seen as Unity vectors, e.g. a body pose's 22 joint positions for a Transform update.</summary>
        public static Span<Vector3> AsVector3s(Span<Vec3> values) => MemoryMarshal.Cast<Vec3, Vector3>(values);

        public static Span<Vec3> AsVec3s(Span<Vector3> values) => MemoryMarshal.Cast<Vector3, Vec3>(values);

        public static Span<Quaternion> AsQuaternions(Span<Quat> values) => MemoryMarshal.Cast<Quat, Quaternion>(values);

        public static Span<Quat> AsQuats(Span<Quaternion> values) => MemoryMarshal.Cast<Quaternion, Quat>(values);

        public static Span<float3> AsFloat3s(Span<Vec3> values) => MemoryMarshal.Cast<Vec3, float3>(values);

        public static Span<quaternion> AsMathQuaternions(Span<Quat> values) => MemoryMarshal.Cast<Quat, quaternion>(values);
    }
}
