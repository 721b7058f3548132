using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class GripToWristTests
    {
        static void AssertClose(Vec3 a, Vec3 b, float tol, string what) =>
            Assert.Less(Vec3.Distance(a, b), tol, what + ": " + a + " vs " + b);

        static void AssertClose(Quat a, Quat b, float tol, string what) =>
            Assert.Less(MathTestUtil.QuatDistance(a, b), tol, what + ": " + a + " vs " + b);

        static DevicePose RandomGrip(Random rng) => new DevicePose(
            new Vec3((float)rng.NextDouble() - 0.5f, 1f + (float)rng.NextDouble(), (float)rng.NextDouble() - 0.5f),
            MathTestUtil.RandomQuat(rng), rng.NextDouble() < 0.7, rng.NextDouble() * 100);

        static GripToWrist RandomOffset(Random rng) => GripToWrist.Mirrored(
            MathTestUtil.RandomUnit(rng) * (float)(0.1 * rng.NextDouble()), MathTestUtil.RandomQuat(rng));

        [Test]
        public void ApplyThenInverseIsTheIdentity()
        {
            var rng = new Random(1);
            for (int i = 0; i < 200; i++)
            {
                GripToWrist g = i % 5 == 0 ? GripToWrist.For((ControllerProfile)(i % 4)) : RandomOffset(rng);
                DevicePose grip = RandomGrip(rng);
                foreach (Device d in new[] { Device.LeftController, Device.RightController })
                {
                    DevicePose back = g.Inverse(d, g.Apply(d, grip));
                    AssertClose(grip.position, back.position, 1e-5f, "position");
                    AssertClose(grip.rotation, back.rotation, 1e-5f, "rotation");
                    Assert.AreEqual(grip.isTracked, back.isTracked);
                    Assert.AreEqual(grip.timestamp, back.timestamp);
                    DevicePose again = g.Apply(d, g.Inverse(d, grip));
                    AssertClose(grip.position, again.position, 1e-5f, "position (inverse first)");
                }
            }
        }

        [Test]
        public void TheRightHandMirrorsTheLeft()
        {
            var rng = new Random(2);
            for (int i = 0; i < 100; i++)
            {
                GripToWrist g = i == 0 ? GripToWrist.For(ControllerProfile.Generic) : RandomOffset(rng);
                DevicePose grip = RandomGrip(rng);
                // The mirror image of a left grip, through the right offset, is the mirror image of the left result.
                var mirroredGrip = new DevicePose(GripToWrist.MirrorX(grip.position), GripToWrist.MirrorX(grip.rotation), grip.isTracked, grip.timestamp);
                DevicePose left = g.Apply(Device.LeftController, grip);
                DevicePose right = g.Apply(Device.RightController, mirroredGrip);
                AssertClose(GripToWrist.MirrorX(left.position), right.position, 1e-5f, "position");
                AssertClose(GripToWrist.MirrorX(left.rotation), right.rotation, 1e-5f, "rotation");
            }
        }

        [Test]
        public void MirroringARotationIsConjugationByTheMirror()
        {
            // Independent of the quaternion formula: M R M v = mirror(R * mirror(v)).
            var rng = new Random(3);
            for (int i = 0; i < 50; i++)
            {
                Quat q = MathTestUtil.RandomQuat(rng);
                Vec3 v = MathTestUtil.RandomUnit(rng);
                AssertClose(GripToWrist.MirrorX(q * GripToWrist.MirrorX(v)), GripToWrist.MirrorX(q) * v, 1e-6f, "mirror");
            }
        }

        [Test]
        public void IdentityPassesThrough()
        {
            var rng = new Random(4);
            DevicePose grip = RandomGrip(rng);
            foreach (Device d in new[] { Device.LeftController, Device.RightController })
            {
                DevicePose p = GripToWrist.Identity.Apply(d, grip);
                Assert.AreEqual(grip.position, p.position);
                AssertClose(grip.rotation, p.rotation, 1e-7f, "rotation");
            }
        }

        [Test]
        public void TheHeadPassesThroughUnchanged()
        {
            var rng = new Random(5);
            DevicePose head = RandomGrip(rng);
            GripToWrist g = RandomOffset(rng);
            DevicePose p = g.Apply(Device.Head, head);
            Assert.AreEqual(head.position, p.position);
            Assert.AreEqual(head.rotation, p.rotation);
            Assert.AreEqual(head.position, g.Inverse(Device.Head, head).position);
        }

        [Test]
        public void TheOffsetMovesThePointByTheStatedDistance()
        {
            var rng = new Random(6);
            for (int i = 0; i < 50; i++)
            {
                float cm = 1f + i;
                Vec3 axis = MathTestUtil.RandomUnit(rng);
                GripToWrist g = GripToWrist.Mirrored(axis * (cm / 100f), MathTestUtil.RandomQuat(rng));
                DevicePose grip = RandomGrip(rng);
                foreach (Device d in new[] { Device.LeftController, Device.RightController })
                {
                    DevicePose p = g.Apply(d, grip);
                    Assert.AreEqual(cm / 100f, Vec3.Distance(grip.position, p.position), 1e-6f);
                    // ... along the grip's own axes: the displacement seen from the grip is the stated offset.
                    Vec3 local = Quat.Inverse(grip.rotation) * (p.position - grip.position);
                    Vec3 stated = d == Device.LeftController ? g.leftPosition : g.rightPosition;
                    AssertClose(stated, local, 1e-6f, "offset in the grip's frame");
                }
            }
        }

        [Test]
        public void TheOpenXrOffsetPutsTheWristWhereTheSpecSays()
        {
            // A left grip at the origin with identity rotation: +X the palm normal, +Z little finger to thumb.
            var grip = new DevicePose(Vec3.Zero, Quat.Identity, true, 0);
            DevicePose c = GripToWrist.For(ControllerProfile.Generic).Apply(Device.LeftController, grip);
            // The wrist's thumb axis (+Z) is the grip's little-finger-to-thumb axis; its fingers (-X) run down the
            // grip's -Y; its palm (-Y) faces the grip's +X (OpenXR: +X leaves the palm of the left hand).
            AssertClose(c.rotation * Vec3.UnitZ, Vec3.UnitZ, 1e-6f, "thumb");
            AssertClose(c.rotation * new Vec3(-1f, 0f, 0f), new Vec3(0f, -1f, 0f), 1e-6f, "fingers");
            AssertClose(c.rotation * new Vec3(0f, -1f, 0f), Vec3.UnitX, 1e-6f, "palm");
            // The model's wrist sits 8 cm behind the grip point along the hand and 3 cm to the back of the hand
            // (devices.py GRIP_OFFSETS at 1.70 m): from the grip, 8 cm along +Y and 3 cm along -X.
            Vec3 modelGripInWrist = new Vec3(-0.08f, -0.03f, 0f);
            Vec3 wrist = c.position - c.rotation * modelGripInWrist;
            AssertClose(wrist, new Vec3(-0.03f, 0.08f, 0f), 1e-6f, "wrist");
            // The right hand: palm faces the grip's -X (OpenXR: +X enters the palm of the right hand).
            DevicePose r = GripToWrist.For(ControllerProfile.Generic).Apply(Device.RightController, grip);
            AssertClose(r.rotation * new Vec3(0f, -1f, 0f), new Vec3(-1f, 0f, 0f), 1e-6f, "right palm");
            AssertClose(r.rotation * Vec3.UnitX, new Vec3(0f, -1f, 0f), 1e-6f, "right fingers");
            AssertClose(r.rotation * Vec3.UnitZ, Vec3.UnitZ, 1e-6f, "right thumb");
        }

        [Test]
        public void UndoingRestoresADisplacedGrip()
        {
            var rng = new Random(7);
            for (int i = 0; i < 100; i++)
            {
                Vec3 offset = MathTestUtil.RandomUnit(rng) * 0.06f;
                Quat turn = MathTestUtil.RandomQuatWithin(rng, 0.6f);
                DevicePose truth = RandomGrip(rng);
                foreach (Device d in new[] { Device.LeftController, Device.RightController })
                {
                    bool left = d == Device.LeftController;
                    Vec3 o = left ? offset : GripToWrist.MirrorX(offset);
                    Quat q = left ? turn : GripToWrist.MirrorX(turn);
                    var displaced = new DevicePose(truth.position + truth.rotation * o, truth.rotation * q, truth.isTracked, truth.timestamp);
                    DevicePose fixedPose = GripToWrist.Undoing(offset, turn).Apply(d, displaced);
                    AssertClose(truth.position, fixedPose.position, 1e-5f, "position");
                    AssertClose(truth.rotation, fixedPose.rotation, 1e-5f, "rotation");
                }
            }
        }

        [Test]
        public void ApplyAllocatesNothing()
        {
            GripToWrist g = GripToWrist.For(ControllerProfile.MetaQuestTouch);
            var grip = new DevicePose(new Vec3(0.1f, 1f, 0.2f), Quat.Identity, true, 0);
            float sink = 0f;
            AllocationMeter.AssertNoAllocation(1000, i => sink += g.Apply((Device)(i % 3), grip).position.x, "GripToWrist.Apply");
            Assert.IsTrue(float.IsFinite(sink));
        }
    }
}
