// Placeholder (replaced by the unity-body engineer at merge): the contract's signatures only, so EgoMDMBody compiles.
using System;
using EgoMDM.Core;
using UnityEngine;

namespace EgoMDM
{
    public sealed class HumanoidDriver : IDisposable
    {
        public static bool TryCreate(Animator animator, out HumanoidDriver driver, out string error)
        {
            driver = null;
            error = "HumanoidDriver is a placeholder on this branch";
            return false;
        }

        public float avatarHeight => 0f;
        public RetargetMode mode { get; set; }
        public void Apply(in BodyPose pose, in BodyShape user, Transform space) { }
        public void Dispose() { }
    }
}
