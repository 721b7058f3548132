// Placeholder (replaced by the unity-inference engineer at merge): the contract's signatures only.
using System;
using UnityEngine;

namespace EgoMDM
{
    public sealed class EgoMDMBody : MonoBehaviour
    {
        EgoMDM.Core.BodyPose _pose;

        public Animator animator { get; set; }
        public IDeviceSource deviceSource { get; set; }
        public Transform trackingSpace { get; set; }
        public bool manualUpdate { get; set; }
        public bool isReady { get; }
        public ref readonly EgoMDM.Core.BodyPose currentPose => ref _pose;

        public event Action<EgoMDMBody> poseUpdated;

        public void Evaluate(double time) => poseUpdated?.Invoke(this);
    }
}
