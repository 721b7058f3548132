namespace EgoMDM.Core
{
    /// <summary>The four chains the analytical IK solves, each (parent, mid, child) as in body-model.md.</summary>
    public enum Limb
    {
        LeftArm = 0,
        RightArm = 1,
        LeftLeg = 2,
        RightLeg = 3,
    }
}
