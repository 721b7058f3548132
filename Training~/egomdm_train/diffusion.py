"""Cosine diffusion schedule, forward noising and DDIM (eta = 0) per Documentation~/model.md.

The schedule is computed in float64 so the C# DiffusionSchedule can reproduce it to ~1e-12; everything the
network sees is float32.
"""
from __future__ import annotations

import math
from typing import Callable, List

import numpy as np
import torch

T = 1000


def cosine_alphabar(steps: int = T) -> np.ndarray:
    """alphaBar_t for t = 0..steps-1, float64."""
    def f(t: float) -> float:
        return math.cos(((t / steps) + 0.008) / 1.008 * math.pi / 2.0) ** 2

    out = np.empty(steps, dtype=np.float64)
    prod = 1.0
    for t in range(steps):
        beta = min(1.0 - f(t + 1) / f(t), 0.999)
        prod *= 1.0 - beta
        out[t] = prod
    return out


def ddim_taus(k: int, steps: int = T) -> List[int]:
    """The K timesteps DDIM visits, ascending (K = 5: 199, 399, 599, 799, 999)."""
    if k < 1 or k > steps:
        raise ValueError(f"sampling steps must be in 1..{steps}, got {k}")
    return [((i + 1) * steps) // k - 1 for i in range(k)]


class Schedule:
    """alphaBar on a device, for training-time noising."""

    def __init__(self, device: torch.device | str = "cpu"):
        self.alphabar64 = cosine_alphabar()
        self.alphabar = torch.tensor(self.alphabar64, dtype=torch.float32, device=device)

    def q_sample(self, x0: torch.Tensor, t: torch.Tensor, eps: torch.Tensor) -> torch.Tensor:
        ab = self.alphabar[t].unsqueeze(-1)
        return ab.sqrt() * x0 + (1.0 - ab).sqrt() * eps


def ddim_step(x: torch.Tensor, x0: torch.Tensor, ab_now, ab_next) -> torch.Tensor:
    """One deterministic DDIM move (eta = 0) of x at alphaBar ``ab_now`` with the estimate x0 to alphaBar
    ``ab_next``: the noise implied by (x, x0) is kept. alphaBars are floats or tensors broadcasting to x."""
    def sqrt(a):
        return a.sqrt() if torch.is_tensor(a) else math.sqrt(a)

    eps = (x - sqrt(ab_now) * x0) / sqrt(1.0 - ab_now)
    return sqrt(ab_next) * x0 + sqrt(1.0 - ab_next) * eps


def ddim_sample(denoise: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], noise: torch.Tensor, k: int,
                alphabar64: np.ndarray | None = None, calls: int | None = None) -> torch.Tensor:
    """Deterministic DDIM from ``noise`` [..., D]; ``denoise(x, t)`` returns x0 with t shaped like x[..., :1].

    The update is computed in float64 and rounded to x's dtype, as the C# DdimSampler does, so the two agree
    to float32 rounding. ``calls`` (a diagnostic, ``evaluate --calls``) stops after that many of the K
    denoiser calls and returns that call's estimate; None runs all K.
    """
    ab = cosine_alphabar() if alphabar64 is None else alphabar64
    taus = ddim_taus(k)
    if calls is not None and not 1 <= calls <= k:
        raise ValueError(f"calls must be in 1..{k}, got {calls}")
    last = 0 if calls is None else k - calls
    x = noise
    x0 = noise
    for i in range(k - 1, -1, -1):
        tau = taus[i]
        t = torch.full(x.shape[:-1] + (1,), float(tau), dtype=x.dtype, device=x.device)
        x0 = denoise(x, t)
        if i == last:
            break
        x = ddim_step(x.double(), x0.double(), float(ab[tau]), float(ab[taus[i - 1]])).to(x.dtype)
    return x0
