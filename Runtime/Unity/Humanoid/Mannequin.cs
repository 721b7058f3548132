// Placeholder (replaced by the unity-body engineer at merge): the contract's signatures only, so EgoMDMBody compiles.
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    public static class Mannequin
    {
        public static Animator Build(Transform parent, in BodyShape shape) => null;
    }
}
