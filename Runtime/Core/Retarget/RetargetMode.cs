// Placeholder (replaced by the core-unity engineer at merge): the contract's signatures only.
namespace EgoMDM.Core
{
    public enum RetargetMode
    {
        ScaleAvatarToUser = 0,
        KeepAvatarProportions = 1,
    }
}
