"""The shape every training loss shares: a per-frame error averaged over valid frames, plus the same error
of the frame-to-frame steps (what keeps the output smooth), averaged over pairs of valid frames, and
optionally of the third differences (the jerk that the Jitter metric measures), averaged over runs of four
valid frames."""
from __future__ import annotations

from typing import Callable, Tuple

import torch


def third_difference(a: torch.Tensor) -> torch.Tensor:
    """[B, T-3, ...] ``a[t+3] - 3 a[t+2] + 3 a[t+1] - a[t]`` along the time axis (dim 1)."""
    return a[:, 3:] - 3.0 * a[:, 2:-1] + 3.0 * a[:, 1:-2] - a[:, :-3]


def masked_mean_with_velocity(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor,
                              per_frame: Callable[[torch.Tensor], torch.Tensor], w_vel: float,
                              w_jerk: float = 0.0) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """pred, target [B, T, ...]; valid [B, T]; ``per_frame`` maps squared differences [B, T, ...] to [B, T].
    Returns (main + w_vel * velocity + w_jerk * jerk, main, velocity). The jerk term compares third
    differences, so it weighs an error's high frequencies (what Jitter sees) far above its slow drift."""
    main = (per_frame((pred - target) ** 2) * valid).sum() / valid.sum().clamp_min(1.0)
    if w_vel > 0 and pred.shape[1] > 1:
        dv = (pred[:, 1:] - pred[:, :-1]) - (target[:, 1:] - target[:, :-1])
        v2 = valid[:, 1:] * valid[:, :-1]
        vel = (per_frame(dv ** 2) * v2).sum() / v2.sum().clamp_min(1.0)
    else:
        vel = torch.zeros((), dtype=pred.dtype, device=pred.device)
    total = main + w_vel * vel
    if w_jerk > 0 and pred.shape[1] > 3:  # skipped at 0, so runs without the option stay bit-identical
        dj = third_difference(pred - target)
        v4 = valid[:, 3:] * valid[:, 2:-1] * valid[:, 1:-2] * valid[:, :-3]
        total = total + w_jerk * (per_frame(dj ** 2) * v4).sum() / v4.sum().clamp_min(1.0)
    return total, main, vel
