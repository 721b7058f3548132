"""EgoMDM network: a recurrent condition encoder (one GRU step per frame) and a per-frame x0 denoiser.

Training runs the encoder over whole windows with torch.nn.GRU (fast); export and the online runtime use
``gru_step``, the same cell written in MatMul/Sigmoid/Tanh because Sentis cannot import the ONNX GRU op.
The encoder's last layer emits ``ctx`` already in the denoiser's residual width, so the denoiser's work on
the condition is paid once per frame rather than once per DDIM step.
"""
from __future__ import annotations

import math
from typing import Tuple

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from .config import ModelConfig

from .layout import BODY, COND_DIM, LEFT_POS, MASK, REST, RIGHT_POS, X_DIM  # noqa: F401 (re-exported)

COND_STD_FLOOR = 1e-2  # e.g. the head's canonical x/z are ~0 in training: runtime rounding must not blow up
X_STD_FLOOR = 1e-3
COND_CLAMP = 8.0       # normalised inputs beyond this are outliers; clamping keeps the recurrent state sane


def gru_step(x: torch.Tensor, h: torch.Tensor, w_ih: torch.Tensor, w_hh: torch.Tensor,
             b_ih: torch.Tensor, b_hh: torch.Tensor) -> torch.Tensor:
    """One step of torch.nn.GRU's cell (gate order r, z, n) with plain ops."""
    gi = F.linear(x, w_ih, b_ih)
    gh = F.linear(h, w_hh, b_hh)
    i_r, i_z, i_n = gi.chunk(3, dim=-1)
    h_r, h_z, h_n = gh.chunk(3, dim=-1)
    r = torch.sigmoid(i_r + h_r)
    z = torch.sigmoid(i_z + h_z)
    n = torch.tanh(i_n + r * h_n)
    return n + z * (h - n)


def timestep_features(t: torch.Tensor, dim: int) -> torch.Tensor:
    """Sinusoidal features of a float step t [..., 1] -> [..., dim]."""
    half = dim // 2
    freqs = torch.exp(torch.arange(half, dtype=torch.float32, device=t.device) * (-math.log(10000.0) / half))
    args = t * freqs
    return torch.cat([torch.sin(args), torch.cos(args)], dim=-1)


_COS_ARG0 = 0.008 / 1.008 * math.pi / 2


def signal_scale(t: torch.Tensor) -> torch.Tensor:
    """sqrt(alphaBar) of the cosine schedule at float step t [..., 1], in closed form (telescoped product,
    model.md): the share of x_t that is signal. Scaling the denoiser's x_t input by it means a nearly pure
    noise input (t near 999) reaches the network nearly zeroed, so per-frame noise cannot leak into x0 there;
    written with Cos/Div so it exports as plain ops."""
    arg = ((t + 1.0) / 1000.0 + 0.008) / 1.008 * (math.pi / 2)
    return torch.clamp(torch.cos(arg) / math.cos(_COS_ARG0), 0.0, 1.0)


class ResidualBlock(nn.Module):
    def __init__(self, width: int, dropout: float = 0.0):
        super().__init__()
        self.drop = nn.Dropout(dropout)
        self.norm = nn.LayerNorm(width)
        self.fc1 = nn.Linear(width, width)
        self.fc2 = nn.Linear(width, width)
        nn.init.zeros_(self.fc2.weight)  # start as identity: a deep stack trains from step one
        nn.init.zeros_(self.fc2.bias)

    def forward(self, z: torch.Tensor) -> torch.Tensor:
        return z + self.fc2(self.drop(F.silu(self.fc1(self.norm(z)))))


class EgoMDM(nn.Module):
    def __init__(self, cfg: ModelConfig, cond_mean: np.ndarray | None = None, cond_std: np.ndarray | None = None,
                 x_mean: np.ndarray | None = None, x_std: np.ndarray | None = None):
        super().__init__()
        self.cfg = cfg
        self.mode = cfg.mode
        self.register_buffer("cond_mean", _vec(cond_mean, COND_DIM, 0.0))
        self.register_buffer("cond_std", _vec(cond_std, COND_DIM, 1.0))
        self.register_buffer("x_mean", _vec(x_mean, X_DIM, 0.0))
        self.register_buffer("x_std", _vec(x_std, X_DIM, 1.0))
        self.proj_rest = nn.Linear(33, cfg.emb_rest)
        self.proj_left = nn.Linear(6, cfg.emb_pos)
        self.proj_right = nn.Linear(6, cfg.emb_pos)
        self.proj_body = nn.Linear(22, cfg.emb_body)
        self.gru_in = cfg.emb_rest + 2 * cfg.emb_pos + 2 + cfg.emb_body
        self.gru = nn.GRU(self.gru_in, cfg.hidden, batch_first=True)
        self.ctx_drop = nn.Dropout(cfg.dropout)
        self.ctx_head = nn.Linear(cfg.hidden, cfg.width)
        self.in_x = nn.Linear(X_DIM, cfg.width)
        self.t_fc1 = nn.Linear(cfg.temb, cfg.temb_hidden)
        self.t_fc2 = nn.Linear(cfg.temb_hidden, cfg.width)
        self.blocks = nn.ModuleList([ResidualBlock(cfg.width, cfg.dropout) for _ in range(cfg.blocks)])
        self.out_norm = nn.LayerNorm(cfg.width)
        self.out = nn.Linear(cfg.width, X_DIM)

    @property
    def hidden(self) -> int:
        return self.cfg.hidden

    @property
    def ctx_dim(self) -> int:
        return self.cfg.width

    # ---- normalisation -------------------------------------------------------------------------------
    def normalise_x(self, x: torch.Tensor) -> torch.Tensor:
        return (x - self.x_mean) / self.x_std

    def denormalise_x(self, xn: torch.Tensor) -> torch.Tensor:
        return xn * self.x_std + self.x_mean

    def gru_inputs(self, cond: torch.Tensor, noise: torch.Tensor | None = None) -> torch.Tensor:
        """Raw (masked) cond [..., 69] -> the GRU's input [..., gru_in]."""
        c = torch.clamp((cond - self.cond_mean) / self.cond_std, -COND_CLAMP, COND_CLAMP)
        if noise is not None:
            c = c + noise
        m = cond[..., MASK]
        e_rest = F.silu(self.proj_rest(c[..., REST]))
        # Masked controllers contribute nothing: the embedding (bias included) is multiplied by the flag.
        e_left = F.silu(self.proj_left(c[..., LEFT_POS])) * m[..., 0:1]
        e_right = F.silu(self.proj_right(c[..., RIGHT_POS])) * m[..., 1:2]
        e_body = F.silu(self.proj_body(c[..., BODY]))
        return torch.cat([e_rest, e_left, e_right, m, e_body], dim=-1)

    # ---- encoder -------------------------------------------------------------------------------------
    def encode_sequence(self, cond: torch.Tensor, h0: torch.Tensor | None = None,
                        noise: torch.Tensor | None = None) -> Tuple[torch.Tensor, torch.Tensor]:
        """cond [B, T, 69] -> ctx [B, T, C], h_T [B, H] (nn.GRU; for training and offline evaluation)."""
        inp = self.gru_inputs(cond, noise)
        hs, hn = self.gru(inp, None if h0 is None else h0.unsqueeze(0).contiguous())
        return self.ctx_head(self.ctx_drop(hs)), hn.squeeze(0)

    def encoder_step(self, cond: torch.Tensor, h: torch.Tensor) -> Tuple[torch.Tensor, torch.Tensor]:
        """cond [B, 69], h [B, H] -> ctx [B, C], h_out [B, H] with plain ops (the exported graph)."""
        x = self.gru_inputs(cond)
        h_out = gru_step(x, h, self.gru.weight_ih_l0, self.gru.weight_hh_l0, self.gru.bias_ih_l0, self.gru.bias_hh_l0)
        return self.ctx_head(h_out), h_out

    # ---- denoiser ------------------------------------------------------------------------------------
    def denoise(self, x_t: torch.Tensor, t: torch.Tensor, ctx: torch.Tensor) -> torch.Tensor:
        """x_t [..., 125] normalised, t [..., 1] float step, ctx [..., C] -> x0 [..., 125] normalised."""
        temb = self.t_fc2(F.silu(self.t_fc1(timestep_features(t, self.cfg.temb))))
        if self.cfg.input_scaling == "sqrt_alphabar":
            x_t = x_t * signal_scale(t)
        z = self.in_x(x_t) + temb + ctx
        for block in self.blocks:
            z = block(z)
        return self.out(self.out_norm(z))

    def regress(self, ctx: torch.Tensor) -> torch.Tensor:
        zeros_x = torch.zeros(ctx.shape[:-1] + (X_DIM,), dtype=ctx.dtype, device=ctx.device)
        zeros_t = torch.zeros(ctx.shape[:-1] + (1,), dtype=ctx.dtype, device=ctx.device)
        return self.denoise(zeros_x, zeros_t, ctx)


class EncoderStepGraph(nn.Module):
    """The exported encoder: (cond, h) -> (ctx, h_out)."""

    def __init__(self, model: EgoMDM):
        super().__init__()
        self.model = model

    def forward(self, cond: torch.Tensor, h: torch.Tensor):
        return self.model.encoder_step(cond, h)


class DenoiserGraph(nn.Module):
    """The exported denoiser: (x_t, t, ctx) -> x0."""

    def __init__(self, model: EgoMDM):
        super().__init__()
        self.model = model

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, ctx: torch.Tensor):
        return self.model.denoise(x_t, t, ctx)


def count_parameters(module: nn.Module) -> int:
    return sum(p.numel() for p in module.parameters())


def parameter_split(model: EgoMDM) -> Tuple[int, int]:
    """(encoder, denoiser) parameter counts."""
    enc = sum(count_parameters(m) for m in (model.proj_rest, model.proj_left, model.proj_right, model.proj_body,
                                             model.gru, model.ctx_head))
    return enc, count_parameters(model) - enc


def _vec(values, n: int, default: float) -> torch.Tensor:
    if values is None:
        return torch.full((n,), default, dtype=torch.float32)
    v = torch.as_tensor(np.asarray(values, dtype=np.float32).reshape(-1))
    if v.numel() != n:
        raise ValueError(f"expected {n} normalisation values, got {v.numel()}")
    return v.clone()


def normalisation_stats(cond: np.ndarray, x: np.ndarray) -> Tuple[np.ndarray, ...]:
    """Mean/std of the (unmasked) training cond and x, float64 accumulation.

    The mask flags keep mean 0 / std 1 so the graph multiplies by the raw 0/1 flag; a near-constant
    signal gets a std floor so it cannot blow up the normalised input.
    """
    def stats(a, floor):
        mean = np.zeros(a.shape[1])
        sq = np.zeros(a.shape[1])
        for s in range(0, a.shape[0], 200_000):  # float64 accumulation without a float64 copy of everything
            chunk = a[s:s + 200_000].astype(np.float64)
            mean += chunk.sum(axis=0)
            sq += (chunk * chunk).sum(axis=0)
        mean /= max(a.shape[0], 1)
        std = np.sqrt(np.maximum(sq / max(a.shape[0], 1) - mean * mean, 0.0))
        return mean, np.maximum(std, floor)

    cm, cs = stats(cond, COND_STD_FLOOR)
    cm[MASK] = 0.0
    cs[MASK] = 1.0
    xm, xs = stats(x, X_STD_FLOOR)
    return (cm.astype(np.float32), cs.astype(np.float32), xm.astype(np.float32), xs.astype(np.float32))
