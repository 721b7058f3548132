using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    /// <summary>The bake's curves, rebuilt from the keys with the animation system's Hermite evaluation.</summary>
    public class HumanoidCurveSetTests
    {
        static float Rebuild(CurveKey[] keys, float t)
        {
            for (int i = 0; i + 1 < keys.Length; i++)
                if (t <= keys[i + 1].Time) return CurveKey.Evaluate(keys[i], keys[i + 1], t);
            return keys[keys.Length - 1].Value;
        }

        static HumanoidCurveSet Sample(int frames)
        {
            var set = new HumanoidCurveSet(frames, 3, 60f);
            var m = new float[3];
            for (int f = 0; f < frames; f++)
            {
                float t = f / 60f;
                m[0] = 0.5f * MathF.Sin(2f * t);
                m[1] = 0.25f;
                m[2] = f < frames / 2 ? 0f : 0.8f;
                Quat q = Quat.YawRotation(1.5f * t);
                if (f % 2 == 1) q = new Quat(-q.x, -q.y, -q.z, -q.w); // the same rotation, flipped sign
                set.SetFrame(f, new Vec3(0.3f * t, 0.9f + 0.02f * MathF.Sin(9f * t), 0f), q, m);
            }
            return set;
        }

        [Test]
        public void EveryReducedCurveIsWithinItsBoundAtEveryFrameAndKeepsFewerKeys()
        {
            HumanoidCurveSet set = Sample(240);
            const float pos = 0.001f, rot = 0.5f, mus = 0.002f;
            var curves = set.Reduce(pos, rot, mus);
            Assert.AreEqual(7 + 3, curves.Count);
            for (int f = 0; f < set.FrameCount; f++)
            {
                float t = f / 60f;
                Assert.AreEqual(set.RootPositions[f].x, Rebuild(curves[0], t), pos * 1.01f, "RootT.x at " + f);
                Assert.AreEqual(set.RootPositions[f].y, Rebuild(curves[1], t), pos * 1.01f, "RootT.y at " + f);
                var q = new Quat(Rebuild(curves[3], t), Rebuild(curves[4], t), Rebuild(curves[5], t), Rebuild(curves[6], t));
                Assert.LessOrEqual(KeyframeReducer.AngleDegrees(Quat.NormalizeSafe(q), set.RootRotations[f]), rot * 1.01f, "RootQ at " + f);
                for (int m = 0; m < 3; m++)
                    Assert.AreEqual(set.Muscles[f * 3 + m], Rebuild(curves[7 + m], t), mus * 1.01f, "muscle " + m + " at " + f);
            }
            Assert.Less(curves[7].Length, 240, "the sine keeps fewer keys than frames");
            Assert.AreEqual(2, curves[8].Length, "a constant keeps its ends");
            Assert.LessOrEqual(curves[9].Length, 4, "a step keeps the frames around it");
        }

        [Test]
        public void SignFlippedRotationsAreBroughtOntoOneHemisphere()
        {
            HumanoidCurveSet set = Sample(10);
            for (int f = 1; f < 10; f++) Assert.GreaterOrEqual(Quat.Dot(set.RootRotations[f - 1], set.RootRotations[f]), 0f);
        }

        [Test]
        public void BadShapesAreRefused()
        {
            Assert.Throws<ArgumentOutOfRangeException>(() => new HumanoidCurveSet(10, 3, 0f));
            Assert.Throws<ArgumentOutOfRangeException>(() => new HumanoidCurveSet(-1, 3, 60f));
            var set = new HumanoidCurveSet(2, 3, 60f);
            Assert.Throws<ArgumentException>(() => set.SetFrame(0, Vec3.Zero, Quat.Identity, new float[2]));
            Assert.Throws<ArgumentOutOfRangeException>(() => set.SetFrame(2, Vec3.Zero, Quat.Identity, new float[3]));
        }
    }
}
