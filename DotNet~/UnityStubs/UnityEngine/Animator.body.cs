// Stand-ins for the Animator members the humanoid driver and the mannequin use (Unity 6 API).
using System;

namespace UnityEngine
{
    public partial class Animator : Behaviour
    {
        public Avatar avatar { get => throw new NotSupportedException(); set => throw new NotSupportedException(); }
        public bool isHuman => throw new NotSupportedException();

        public Transform GetBoneTransform(HumanBodyBones humanBoneId) => throw new NotSupportedException();
    }
}
