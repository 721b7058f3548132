// Placeholder (replaced by the core-unity engineer at merge): core-unity's signatures only, so EgoMDMBody
// compiles; this body never calibrates.
namespace EgoMDM.Core
{
    public sealed class StandingHeightCalibrator
    {
        int _count;

        public StandingHeightCalibrator(int capacity = 1024) { }

        public int Count => _count;

        public void Clear() => _count = 0;

        public void Add(in DevicePose hmd) => _count++;

        public bool TryCalibrate(out BodyShape shape, out float height, out string error)
        {
            shape = BodyShape.Default;
            height = 0f;
            error = "height calibration is a placeholder on this branch";
            return false;
        }
    }
}
