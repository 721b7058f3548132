namespace EgoMDM.Core
{
    /// <summary>How a model's denoiser is sampled (model.md): DDIM over the cosine schedule, or one regression call.</summary>
    public enum MotionModelMode
    {
        Diffusion = 0,
        Regression = 1,
    }
}
