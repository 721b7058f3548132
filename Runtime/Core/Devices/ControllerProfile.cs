// Placeholder (replaced by the core-unity engineer at merge): the contract's names only, so EgoMDMBody compiles.
namespace EgoMDM.Core
{
    public enum ControllerProfile
    {
        Generic,
        MetaQuestTouch,
        ValveIndex,
        PicoController,
    }
}
