// Placeholder (replaced by the unity-body engineer at merge): the contract's signatures only, so EgoMDMBody compiles.
using UnityEngine;

namespace EgoMDM
{
    public static class DeviceSources
    {
        public static IDeviceSource CreateDefault(Transform trackingSpace) => null;
    }
}
