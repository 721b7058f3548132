namespace EgoMDM.Core
{
    /// <summary>
    /// The controller whose grip pose a device source reports, which selects the grip-to-wrist offset
    /// (<see cref="GripToWrist.For"/>; controllers.md says where each number comes from).
    /// </summary>
    public enum ControllerProfile
    {
        /// <summary>Any controller whose pose follows OpenXR's grip pose definition.</summary>
        Generic = 0,
        /// <summary>Meta Quest Touch (OpenXR <c>/interaction_profiles/oculus/touch_controller</c> and its Plus/Pro variants).</summary>
        MetaQuestTouch = 1,
        /// <summary>Valve Index (<c>/interaction_profiles/valve/index_controller</c>).</summary>
        ValveIndex = 2,
        /// <summary>Pico 4 / Neo 3 (<c>/interaction_profiles/bytedance/pico4_controller</c>, Pico's own OpenXR plugin).</summary>
        PicoController = 3,
    }
}
