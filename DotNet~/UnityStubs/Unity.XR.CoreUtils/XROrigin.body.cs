// Stand-in for com.unity.xr.core-utils 2.5.3 Runtime/XROrigin.cs (the members the VR rig sample sets).
using System;
using UnityEngine;

namespace Unity.XR.CoreUtils
{
    public partial class XROrigin : MonoBehaviour
    {
        public enum TrackingOriginMode
        {
            NotSpecified,
            Device,
            Floor,
            Unbounded,
        }

        public Camera Camera { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public GameObject Origin { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public GameObject CameraFloorOffsetObject { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public TrackingOriginMode RequestedTrackingOriginMode { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
    }
}
