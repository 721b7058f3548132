"""Playback-speed augmentation of cached frames: the same motion performed faster or slower.

Why: the held-out styles differ from the training ones above all in tempo (``elderly`` moves slowly,
``youthful`` briskly), and a model that has only seen each training style's own tempo ties leg motion to
it. Resampling a window at speed ``f`` (``f > 1`` faster) gives the trainer those tempos for free.

Everything in ``cond`` and ``x`` is a per-frame quantity in that frame's canonical frame, so a frame at
a fractional source position is the linear interpolation of its two neighbours (60 Hz frames are close:
rot6d columns and twist pairs stay near unit length and the decoder re-orthonormalises them anyway).
Velocities are the exception: played ``f`` times faster they are ``f`` times larger, so the ``cond``
velocity channels are scaled. Contact labels become interpolated probabilities.
"""
from __future__ import annotations

import math

import numpy as np

# cond channels that are rates (signals.md): head linvel, head angvel, left angvel, right angvel,
# left linvel, right linvel.
COND_VELOCITY = np.r_[9:12, 12:15, 21:24, 30:33, 36:39, 42:45]


def draw_speed(rng: np.random.Generator, low: float, high: float) -> float:
    """Log-uniform in [low, high] (as likely to halve as to double); exactly 1 when low == high == 1."""
    if not (0.0 < low <= high):
        raise ValueError(f"speed range must satisfy 0 < low <= high, got [{low}, {high}]")
    if low == high:
        return float(low)
    return float(math.exp(rng.uniform(math.log(low), math.log(high))))


def fit_speed(speed: float, clip_len: int, frames: int) -> float:
    """The speed clamped so that ``frames`` output frames need at most the clip's frames (slower is always
    possible; a short clip cannot be played fast for a long window)."""
    if frames <= 1:
        return speed
    return min(speed, (clip_len - 1) / (frames - 1)) if clip_len > 1 else 1.0


def positions(start: float, speed: float, count: int) -> np.ndarray:
    """Source frame positions (float) of ``count`` output frames from ``start``."""
    return start + speed * np.arange(count, dtype=np.float64)


def sample_rows(rows: np.ndarray, pos: np.ndarray) -> np.ndarray:
    """``rows`` [L, D] read at float positions ``pos`` (in [0, L-1]) by linear interpolation, float32."""
    pos = np.clip(pos, 0.0, rows.shape[0] - 1)
    i0 = np.floor(pos).astype(np.int64)
    i1 = np.minimum(i0 + 1, rows.shape[0] - 1)
    w = (pos - i0).astype(np.float32)[:, None]
    a, b = rows[i0], rows[i1]
    return a + (b - a) * w


def warp_cond(rows: np.ndarray, pos: np.ndarray, speed: float) -> np.ndarray:
    """Unmasked ``cond`` rows at ``pos`` as a device would report them at ``speed`` (velocities scaled)."""
    out = sample_rows(rows, pos)
    if speed != 1.0:
        out[:, COND_VELOCITY] *= np.float32(speed)
    return out
