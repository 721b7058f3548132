using System;
using EgoMDM.Core;
using NUnit.Framework;

namespace EgoMDM.Tests
{
    public class IkPresetsTests
    {
        [Test]
        public void EveryPresetIsNamedBackDistinctAndWithinTheSolversBounds()
        {
            Assert.AreEqual("Default", IkPresets.NameOf(IkSettings.Default));
            for (int i = 0; i < IkPresets.Names.Length; i++)
            {
                IkSettings s = IkPresets.Get(IkPresets.Names[i]);
                Assert.AreEqual(IkPresets.Names[i], IkPresets.NameOf(s));
                foreach (Limb limb in new[] { Limb.LeftArm, Limb.RightArm, Limb.LeftLeg, Limb.RightLeg })
                {
                    LimbSettings l = s.Get(limb);
                    LimbSettings clean = l.Sanitized(LimbSettings.DefaultFor(limb));
                    Assert.AreEqual(clean.minBendDegrees, l.minBendDegrees, IkPresets.Names[i] + " " + limb);
                    Assert.AreEqual(clean.maxBendDegrees, l.maxBendDegrees, IkPresets.Names[i] + " " + limb);
                    Assert.AreEqual(clean.maxReach, l.maxReach, IkPresets.Names[i] + " " + limb);
                    Assert.AreEqual(clean.softness, l.softness, IkPresets.Names[i] + " " + limb);
                }
                for (int k = 0; k < i; k++)
                    Assert.AreNotEqual(IkPresets.Names[k], IkPresets.NameOf(s));
            }
            IkSettings custom = IkSettings.Default;
            custom.footPlantWeight = 0.3f;
            Assert.IsNull(IkPresets.NameOf(custom));
            Assert.IsFalse(IkPresets.TryGet("nope", out _));
            Assert.IsTrue(IkPresets.TryGet(" stiff LEGS ", out _));
            Assert.Throws<ArgumentException>(() => IkPresets.Get("nope"));
        }
    }

    public class IkOrbitCircleTests
    {
        [Test]
        public void TheMidJointLiesOnTheCircleAndEveryPointOfItKeepsTheBoneLengths()
        {
            Vec3 root = new Vec3(0.1f, 1.4f, 0f), mid = new Vec3(0.3f, 1.2f, 0.15f), end = new Vec3(0.25f, 0.9f, 0.3f);
            Assert.IsTrue(IkOrbitCircle.TryOf(root, mid, end, out IkOrbitCircle c));
            Assert.AreEqual(1f, c.Normal.Length, 1e-5f);
            Assert.AreEqual(c.Radius, (mid - c.Center).Length, 1e-5f);
            Assert.AreEqual(0f, Vec3.Dot(mid - c.Center, c.Normal), 1e-5f);
            // Any point on the circle: the same distances to root and end (brute force around the circle).
            Vec3 u = (mid - c.Center) * (1f / c.Radius);
            Vec3 v = Vec3.Cross(c.Normal, u);
            float upper = (mid - root).Length, lower = (end - mid).Length;
            for (int k = 0; k < 12; k++)
            {
                float a = k * MathF.PI / 6f;
                Vec3 p = c.Center + c.Radius * (MathF.Cos(a) * u + MathF.Sin(a) * v);
                Assert.AreEqual(upper, (p - root).Length, 1e-5f);
                Assert.AreEqual(lower, (end - p).Length, 1e-5f);
            }
            Assert.IsFalse(IkOrbitCircle.TryOf(root, mid, root, out _));
            Assert.IsFalse(IkOrbitCircle.TryOf(root, new Vec3(float.NaN, 0, 0), end, out _));
        }
    }

    public class HumanoidCurveNamesTests
    {
        [Test]
        public void FingerMusclesAreNamedPerHandAndTheRestAsTheirMuscle()
        {
            Assert.AreEqual("LeftHand.Thumb.1 Stretched", HumanoidCurveNames.OfMuscle("Left Thumb 1 Stretched"));
            Assert.AreEqual("RightHand.Little.Spread", HumanoidCurveNames.OfMuscle("Right Little Spread"));
            Assert.AreEqual("RightHand.Index.3 Stretched", HumanoidCurveNames.OfMuscle("Right Index 3 Stretched"));
            Assert.AreEqual("Left Arm Down-Up", HumanoidCurveNames.OfMuscle("Left Arm Down-Up"));
            Assert.AreEqual("Left Hand In-Out", HumanoidCurveNames.OfMuscle("Left Hand In-Out"));
            Assert.AreEqual("Spine Front-Back", HumanoidCurveNames.OfMuscle("Spine Front-Back"));
            Assert.AreEqual(3, HumanoidCurveNames.RootPosition.Length);
            Assert.AreEqual(4, HumanoidCurveNames.RootRotation.Length);
        }
    }

    public class RecordingReadoutTests
    {
        [Test]
        public void ElapsedAndSizeReadAsTheWindowShowsThem()
        {
            Assert.AreEqual("0:00.0", RecordingReadout.Elapsed(0));
            Assert.AreEqual("1:05.2", RecordingReadout.Elapsed(65.29));
            Assert.AreEqual("59:59.9", RecordingReadout.Elapsed(3599.99));
            Assert.AreEqual("1:02:05", RecordingReadout.Elapsed(3725.5));
            Assert.AreEqual("0:00.0", RecordingReadout.Elapsed(double.NaN));
            Assert.AreEqual("0:00.0", RecordingReadout.Elapsed(-3));
            Assert.AreEqual("1023 B", RecordingReadout.Size(1023));
            Assert.AreEqual("1.5 KB", RecordingReadout.Size(1536));
            Assert.AreEqual("2.0 MB", RecordingReadout.Size(2L * 1024 * 1024));
            Assert.AreEqual("3.00 GB", RecordingReadout.Size(3L * 1024 * 1024 * 1024));
            Assert.AreEqual("0 B", RecordingReadout.Size(-1));
        }
    }

    public class RecordingMetadataTests
    {
        [Test]
        public void ARecordingCarriesTheBodyItWasDecodedWithAndItsSource()
        {
            BodyShape shape = BodyShape.Default.Scaled(1.1f);
            SessionMetadata m = RecordingMetadata.For(shape, 0f, 1.7e9, 72f, new[] { new System.Collections.Generic.KeyValuePair<string, string>("scene", "Lab") });
            var s = new Session { metadata = m };
            s.samples = new[] { new DeviceSample(0, new DevicePose(new Vec3(0, 1.7f, 0), Quat.Identity, true, 1.0)) };
            Session back = SessionReader.Read(SessionWriter.ToBytes(s)).Session;
            BodyShape replayed = SessionReplay.ShapeOf(back);
            for (int j = 0; j < Skeleton.JointCount; j++) Assert.AreEqual(shape.Offset(j), replayed.Offset(j), "joint " + j);
            Assert.AreEqual(shape.Height, back.metadata.userHeight, 1e-5f);
            Assert.AreEqual(RecordingMetadata.SourceValue, back.metadata.GetTag("source"));
            Assert.AreEqual("Lab", back.metadata.GetTag("scene"));
            Assert.AreEqual(72f, back.metadata.devices[1].nominalRate);
        }
    }
}
