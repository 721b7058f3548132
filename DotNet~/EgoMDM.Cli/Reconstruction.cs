using EgoMDM.Core;

namespace EgoMDM.Cli
{
    /// <summary>A session replayed through the tracker: one predicted pose per ground-truth frame (or per tick).</summary>
    public sealed class Reconstruction
    {
        public string Name;
        public int Frames;
        public double[] Times;
        /// <summary>Predicted global joint positions, Frames * 22.</summary>
        public Vec3[] Joints;
        /// <summary>Predicted local rotations (entry 0 the pelvis's world rotation), Frames * 22.</summary>
        public Quat[] LocalRotations;
        public Vec3[] Roots;
        /// <summary>World device positions at each frame, Frames * 3, and whether the model saw them tracked.</summary>
        public Vec3[] Devices;
        public bool[] DeviceTracked;
        /// <summary>The HMD's rotation at the first frame: the filmstrip looks at the user from that heading.</summary>
        public Quat FirstHeadRotation = Quat.Identity;
        public bool HasGroundTruth;
        public MetricResults Metrics;
        public TrackerCounters Counters;
        public BodyShape Shape;
        public int SessionDamage;
    }
}
