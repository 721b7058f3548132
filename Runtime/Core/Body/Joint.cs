namespace EgoMDM.Core
{
    /// <summary>SMPL's 22 body joints in the contract's order (body-model.md); the value is the joint index.</summary>
    public enum Joint
    {
        Pelvis = 0,
        LeftHip = 1,
        RightHip = 2,
        Spine1 = 3,
        LeftKnee = 4,
        RightKnee = 5,
        Spine2 = 6,
        LeftAnkle = 7,
        RightAnkle = 8,
        Spine3 = 9,
        LeftFoot = 10,
        RightFoot = 11,
        Neck = 12,
        LeftCollar = 13,
        RightCollar = 14,
        Head = 15,
        LeftShoulder = 16,
        RightShoulder = 17,
        LeftElbow = 18,
        RightElbow = 19,
        LeftWrist = 20,
        RightWrist = 21,
    }
}
