// Placeholder (replaced by the core-unity engineer at merge): For(profile) and Apply(Device, in DevicePose) as the
// contract names them (their exact return types are a guess; EgoMDMBody calls them in one place); no offset here.
namespace EgoMDM.Core
{
    public readonly struct GripToWrist
    {
        public static GripToWrist For(ControllerProfile profile) => default;

        public DevicePose Apply(Device device, in DevicePose grip) => grip;
    }
}
