namespace UnityEngine
{
    public partial class HumanPoseHandler
    {
        public HumanPoseHandler(Avatar avatar, Transform root) { }
        public void GetHumanPose(ref HumanPose humanPose) { }
    }
}
