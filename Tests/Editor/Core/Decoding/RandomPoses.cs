using System;
using EgoMDM.Core;

namespace EgoMDM.Tests
{
    /// <summary>Random plausible bodies and poses for the encode/decode tests.</summary>
    static class RandomPoses
    {
        static float Uniform(Random rng, float lo, float hi) => lo + (float)rng.NextDouble() * (hi - lo);

        /// <summary>Default shape scaled overall and per bone by a few percent, with the four free offsets moved.</summary>
        public static BodyShape Shape(Random rng)
        {
            BodyShape s = BodyShape.Default.Scaled(Uniform(rng, 0.65f, 1.15f));
            for (int j = 1; j < Skeleton.JointCount; j++)
            {
                if (Skeleton.IsMainChild(j)) s[j] = s[j] * Uniform(rng, 0.9f, 1.1f);
                else s[j] = s[j] + new Vec3(Uniform(rng, -0.01f, 0.01f), Uniform(rng, -0.01f, 0.01f), Uniform(rng, -0.01f, 0.01f));
            }
            return s;
        }

        static Quat Perturb(Random rng, float maxAngle) => MathTestUtil.RandomQuatWithin(rng, maxAngle);

        /// <summary>
        /// Local rotations within loose human limits: elbows and knees bend 10-120 degrees about an axis perpendicular
        /// to the bone (the limb never straight, so the reach cap never binds) and twist up to 1 rad; other joints
        /// turn up to 0.5-1 rad; the feet stay identity as the sample defines them. Entry 0 is the world rotation.
        /// </summary>
        public static void Local(Random rng, in BodyShape shape, Span<Quat> local22)
        {
            for (int j = 0; j < Skeleton.JointCount; j++) local22[j] = Perturb(rng, 0.5f);
            local22[0] = Quat.YawRotation(Uniform(rng, -3.1f, 3.1f)) * Perturb(rng, 0.3f);
            foreach (int j in new[] { 16, 17, 1, 2 }) local22[j] = Perturb(rng, 1.0f);
            foreach (int j in new[] { 18, 19, 4, 5 })
            {
                Vec3 bone = shape[Skeleton.MainChild(j)];
                Vec3 n = bone / bone.Length;
                Vec3 axis = Vec3.Cross(n, MathTestUtil.RandomUnit(rng));
                Quat bend = Rotation.FromAxisAngle(axis, Uniform(rng, 10f, 120f) * MathF.PI / 180f);
                local22[j] = bend * Rotation.FromAxisAngle(n, Uniform(rng, -1f, 1f));
            }
            local22[10] = Quat.Identity;
            local22[11] = Quat.Identity;
        }

        /// <summary>Controller held near the wrist with an arbitrary orientation.</summary>
        public static DevicePose ControllerNear(Random rng, Vec3 wrist, bool tracked) =>
            new DevicePose(wrist + MathTestUtil.RandomUnit(rng) * 0.08f, MathTestUtil.RandomQuat(rng), tracked, 0.0);
    }
}
