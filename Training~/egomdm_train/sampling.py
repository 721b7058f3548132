"""Offline inference with the trained torch model, reproducing the online runtime frame by frame.

``predict_sequence`` is what evaluation calls: the recurrent state starts at zeros on frame 0, each frame is
denoised from its own Pcg32 noise (one continuing generator, 125 gaussians per frame in element order, as
the C# runtime draws them), so a run here matches the exported graphs driven by the C# pipeline.
"""
from __future__ import annotations

import os
from typing import Optional

import numpy as np
import torch

from .config import config_from_dict
from .diffusion import cosine_alphabar, ddim_sample
from .layout import COND_DIM, X_DIM
from .model import EgoMDM

DEFAULT_STEPS = 5
_MULT = 6364136223846793005
_INC = ((0xDA3E39CB94B95BDB << 1) | 1) & 0xFFFFFFFFFFFFFFFF
_M64 = 0xFFFFFFFFFFFFFFFF
_BLOCK = 4096


def pcg32_uints(seed: int, n_raw: int) -> np.ndarray:
    """The first ``n_raw`` NextUInt() values of Pcg32(seed) (signals.md), uint64 holding 32-bit values,
    vectorised: bit-identical to ``rng.Pcg32`` and the C# core.

    The LCG is advanced a whole block at a time (state_{k+B} = A_B state_k + C_B), so a long sequence costs
    numpy operations per block instead of Python operations per draw; the output permutation is the same.
    """
    state = 0
    state = (state * _MULT + _INC) & _M64          # next() after state = 0
    state = (state + (seed & _M64)) & _M64
    state = (state * _MULT + _INC) & _M64          # next() after adding the seed
    # The LCG states that feed the outputs, for the first block, sequentially in Python ints.
    first = np.empty(min(_BLOCK, max(n_raw, 1)), dtype=np.uint64)
    s = state
    for i in range(first.size):
        first[i] = s
        s = (s * _MULT + _INC) & _M64
    a_b, c_b = 1, 0
    for _ in range(first.size):                    # compose the affine map B times: x -> a x + c
        a_b, c_b = (a_b * _MULT) & _M64, (c_b * _MULT + _INC) & _M64
    a_np, c_np = np.uint64(a_b), np.uint64(c_b)
    blocks = []
    cur = first
    done = 0
    with np.errstate(over="ignore"):
        while done < n_raw:
            blocks.append(cur)
            done += cur.size
            cur = cur * a_np + c_np
        old = np.concatenate(blocks)[:n_raw]
        xs = (((old >> np.uint64(18)) ^ old) >> np.uint64(27)) & np.uint64(0xFFFFFFFF)
        rot = old >> np.uint64(59)
        return ((xs >> rot) | (xs << ((np.uint64(32) - rot) & np.uint64(31)))) & np.uint64(0xFFFFFFFF)


def pcg32_gaussians(seed: int, count: int) -> np.ndarray:
    """The first ``count`` NextGaussian() values of Pcg32(seed) (signals.md), float64, vectorised.

    The integers are the generator's exactly; numpy's vectorised log and cos may differ from the scalar maths
    of ``Pcg32.next_gaussian`` (and from one CPU to another) by an ulp or so.
    """
    out = pcg32_uints(seed, 2 * count)
    u = out.astype(np.float64) / 4294967296.0
    u1, u2 = u[0::2], u[1::2]
    return np.sqrt(-2.0 * np.log(1.0 - u1)) * np.cos(2.0 * np.pi * u2)


def frame_noise(seed: int, frames: int, refresh: float = 0.0) -> np.ndarray:
    """Initial DDIM noise [frames, 125] float32: fresh draws e_t frame after frame from one Pcg32(seed), made
    temporally coherent (model.md): n_0 = e_0, n_t = sqrt(1 - r) n_{t-1} + sqrt(r) e_t in float32, exactly as
    the C# MotionSampler. r = 0 (default) reuses n_0 on every frame; r = 1 gives independent noise per frame."""
    fresh = pcg32_gaussians(seed, frames * X_DIM).astype(np.float32).reshape(frames, X_DIM)
    r = min(max(float(refresh), 0.0), 1.0) if np.isfinite(refresh) else 0.0
    if r == 1.0 or frames == 0:
        return fresh
    keep, new = np.float32(np.sqrt(1.0 - r)), np.float32(np.sqrt(r))
    out = np.empty_like(fresh)
    out[0] = fresh[0]
    for t in range(1, frames):
        out[t] = keep * out[t - 1] + new * fresh[t]
    return out


def load_checkpoint(path: str) -> dict:
    """torch.load of our own checkpoints (torch 2.6+ defaults to weights_only, which refuses the optimizer
    state's plain Python values)."""
    import inspect
    if "weights_only" in inspect.signature(torch.load).parameters:
        return torch.load(path, map_location="cpu", weights_only=False)
    return torch.load(path, map_location="cpu")


def model_from_checkpoint(ckpt: dict) -> EgoMDM:
    values = dict(ckpt["config"])
    # Checkpoints saved before the option existed: the input scaling arrived together with "shared_t", so that
    # key tells whether the weights were trained with it.
    legacy = "sqrt_alphabar" if "shared_t" in values else "none"
    values["model"] = {"input_scaling": legacy, **values.get("model", {})}
    cfg = config_from_dict(values)
    model = EgoMDM(cfg.model)
    # A run with weight averaging (config "ema") ships the average; the raw weights are only for --resume.
    model.load_state_dict(ckpt["ema"] if ckpt.get("ema") is not None else ckpt["model"])
    model.eval()
    return model


def resolve_checkpoint(path: str) -> str:
    """A checkpoint file, or a run folder (its best.pt, else last.pt)."""
    if os.path.isdir(path):
        for name in ("best.pt", "last.pt"):
            candidate = os.path.join(path, name)
            if os.path.isfile(candidate):
                return candidate
        raise FileNotFoundError(f"{path}: no best.pt or last.pt (is this a Training~/runs/<name> folder?)")
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such checkpoint")
    return path


def load_model(path: str) -> EgoMDM:
    ckpt = load_checkpoint(resolve_checkpoint(path))
    return model_from_checkpoint(ckpt)


@torch.no_grad()
def predict_sequence(model: EgoMDM, cond: np.ndarray, steps: Optional[int] = DEFAULT_STEPS,
                     seed: int = 0, noise_refresh: float = 0.0, calls: Optional[int] = None) -> np.ndarray:
    """cond [n, 69] (already masked) -> de-normalised x0 [n, 125] float32.

    Diffusion: DDIM with ``steps`` steps from Pcg32(seed) noise, temporally coherent by ``noise_refresh``
    (see ``frame_noise``), stopped after ``calls`` denoiser calls when given (``ddim_sample``); regression:
    one call with x = 0, t = 0.
    """
    cond = np.asarray(cond, dtype=np.float32)
    if cond.ndim != 2 or cond.shape[1] != COND_DIM:
        raise ValueError(f"cond must be [n, {COND_DIM}], got {cond.shape}")
    n = cond.shape[0]
    if n == 0:
        return np.zeros((0, X_DIM), dtype=np.float32)
    device = next(model.parameters()).device
    c = torch.from_numpy(np.nan_to_num(cond, nan=0.0, posinf=0.0, neginf=0.0)).to(device).unsqueeze(0)
    ctx, _ = model.encode_sequence(c)
    ctx = ctx.squeeze(0)
    if model.mode == "regression":
        xn = model.regress(ctx)
    else:
        k = DEFAULT_STEPS if steps is None else int(steps)
        noise = torch.from_numpy(frame_noise(seed, n, noise_refresh)).to(device)
        xn = ddim_sample(lambda x, t: model.denoise(x, t, ctx), noise, k, _ALPHABAR, calls)
    return model.denormalise_x(xn).cpu().numpy().astype(np.float32)


_ALPHABAR = cosine_alphabar()
