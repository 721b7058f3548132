using System;

namespace EgoMDM.Core
{
    /// <summary>
    /// The circle a limb's mid joint (elbow, knee) can swing on while the root (shoulder, hip) and the end (wrist,
    /// ankle) stay put: the analytical IK picks one point of it (the swivel). Its plane is perpendicular to the
    /// root-to-end axis, its centre is the mid joint's foot on that axis, its radius the mid joint's distance from it.
    /// The inspector draws it so that a bend limit's effect on the knee or elbow can be seen.
    /// </summary>
    public readonly struct IkOrbitCircle
    {
        public readonly Vec3 Center;
        /// <summary>Unit root-to-end direction (the circle's normal).</summary>
        public readonly Vec3 Normal;
        public readonly float Radius;

        public IkOrbitCircle(Vec3 center, Vec3 normal, float radius)
        {
            Center = center;
            Normal = normal;
            Radius = radius;
        }

        /// <summary>False (no circle) when root and end coincide or a position is not finite.</summary>
        public static bool TryOf(Vec3 root, Vec3 mid, Vec3 end, out IkOrbitCircle circle)
        {
            circle = default;
            if (!root.IsFinite || !mid.IsFinite || !end.IsFinite) return false;
            Vec3 axis = end - root;
            float length = axis.Length;
            if (!(length > 1e-6f)) return false;
            Vec3 n = axis * (1f / length);
            float along = Vec3.Dot(mid - root, n);
            Vec3 center = root + n * along;
            float radius = (mid - center).Length;
            circle = new IkOrbitCircle(center, n, radius);
            return true;
        }
    }
}
