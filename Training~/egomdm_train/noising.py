"""What the denoiser is trained on: at which diffusion step, and noised from what.

Plain diffusion training noises the data at a uniform step. The runtime differs in two ways that these
options bring into training (both off by default, neither touches a regression run): it calls the denoiser
at only K steps (``sampler_t``), and every call after the first sees an input built from the model's own
first estimate rather than from the data (``own_estimate``).
"""
from __future__ import annotations

from typing import Tuple

import torch

from .config import TrainConfig
from .diffusion import T, Schedule, ddim_step, ddim_taus
from .model import EgoMDM


def denoiser_inputs(model: EgoMDM, schedule: Schedule, x0n: torch.Tensor, ctx: torch.Tensor, cfg: TrainConfig
                    ) -> Tuple[torch.Tensor, torch.Tensor]:
    """(x_t [B, T, D], t [B, T] long) for the normalised data x0n [B, T, D] under the config's options."""
    t = torch.randint(0, T, x0n.shape[:-1], device=x0n.device)
    if cfg.shared_t > 0:
        # At runtime every frame is denoised at the same tau with its own noise; windows trained that
        # way make the velocity term punish exactly the frame-to-frame noise leak that shows as jitter.
        shared = torch.rand(t.shape[0], 1, device=x0n.device) < cfg.shared_t
        t = torch.where(shared, t[:, :1].expand_as(t), t)
    t = sampler_timesteps(t, cfg.sampler_t, cfg.sampler_steps)
    eps = torch.randn_like(x0n)
    x_t = schedule.q_sample(x0n, t, eps)
    if cfg.own_estimate > 0:
        x_t = own_estimate_inputs(model, schedule, x_t, t, eps, ctx, cfg.own_estimate)
    return x_t, t


def sampler_timesteps(t: torch.Tensor, share: float, k: int) -> torch.Tensor:
    """Diffusion steps t [B, T] with a ``share`` of the windows moved, all frames alike, to one of the K steps
    the runtime DDIM sampler visits (``ddim_taus(k)``, each equally likely).

    Uniform t spends almost none of the training on the few steps the sampler actually calls: the first call's
    tau = T - 1, where x_t is pure noise and the estimate comes from the condition alone, is one step in T.
    Keeping the other windows at uniform t keeps every K of the seed's Table 1 working.
    """
    if share <= 0:
        return t
    taus = torch.tensor(ddim_taus(k), dtype=t.dtype, device=t.device)
    pick = taus[torch.randint(0, k, (t.shape[0], 1), device=t.device)].expand_as(t)
    on = torch.rand(t.shape[0], 1, device=t.device) < share
    return torch.where(on, pick, t)


def own_estimate_inputs(model: EgoMDM, schedule: Schedule, x_t: torch.Tensor, t: torch.Tensor,
                        eps: torch.Tensor, ctx: torch.Tensor, share: float) -> torch.Tensor:
    """Noised inputs as the sampler's later DDIM steps see them, for a ``share`` of the windows.

    At runtime only the first denoiser call (tau = T - 1) sees pure noise; every later call sees x_tau built
    from the model's own estimate x0_hat, which carries its errors, while training noises the true x0. A
    denoiser trained only on the latter trusts x_tau at small tau and carries the first estimate's errors
    forward (egomdm-v6, 100 held-out clips: MPJPE 3.78 after the first call, 3.84 after the fifth). So these
    windows get x_t = sqrt(ab_t) x0_hat + sqrt(1 - ab_t) eps_hat, the DDIM step from x_{T-1} = eps to t, with
    x0_hat the model's own (gradient-free) first estimate; the target stays the data, so the later calls
    learn to correct the first one. At t = T - 1 this is eps itself, as before.
    """
    chosen = torch.rand(x_t.shape[0], device=x_t.device) < share
    if not bool(chosen.any()):
        return x_t
    top = torch.full(t.shape + (1,), float(T - 1), dtype=x_t.dtype, device=x_t.device)
    with torch.no_grad():
        x0_hat = model.denoise(eps, top, ctx)
        own = ddim_step(eps, x0_hat, schedule.alphabar[T - 1], schedule.alphabar[t].unsqueeze(-1))
    return torch.where(chosen[:, None, None], own, x_t)
