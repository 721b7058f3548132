"""The shape every training loss shares: a per-frame error averaged over valid frames, plus the same error
of the frame-to-frame steps (what keeps the output smooth), averaged over pairs of valid frames."""
from __future__ import annotations

from typing import Callable, Tuple

import torch


def masked_mean_with_velocity(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor,
                              per_frame: Callable[[torch.Tensor], torch.Tensor], w_vel: float
                              ) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """pred, target [B, T, ...]; valid [B, T]; ``per_frame`` maps squared differences [B, T, ...] to [B, T].
    Returns (main + w_vel * velocity, main, velocity)."""
    main = (per_frame((pred - target) ** 2) * valid).sum() / valid.sum().clamp_min(1.0)
    if w_vel > 0 and pred.shape[1] > 1:
        dv = (pred[:, 1:] - pred[:, :-1]) - (target[:, 1:] - target[:, :-1])
        v2 = valid[:, 1:] * valid[:, :-1]
        vel = (per_frame(dv ** 2) * v2).sum() / v2.sum().clamp_min(1.0)
    else:
        vel = torch.zeros((), dtype=pred.dtype, device=pred.device)
    return main + w_vel * vel, main, vel
