// Placeholder (replaced by the core-unity engineer at merge): TryFromHeight with core-unity's signature, so
// EgoMDMBody compiles; this body scales the default body without core-unity's margin rule.
namespace EgoMDM.Core
{
    public static class HeightCalibration
    {
        public const float MinHeight = 1.0f, MaxHeight = 2.3f;

        public static bool TryFromHeight(float height, out BodyShape shape, out string error)
        {
            shape = BodyShape.Default;
            if (!(height >= MinHeight && height <= MaxHeight))
            {
                error = $"the entered height {height} m is outside {MinHeight}..{MaxHeight} m";
                return false;
            }
            shape = BodyShape.Default.Scaled(height / BodyShape.Default.Height);
            error = null;
            return true;
        }
    }
}
