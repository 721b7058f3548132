"""Synthetic controller-position masking (Documentation~/signals.md, "Synthetic masking").

Masks are float arrays with 1 = tracked, 0 = masked; left and right controller.
"""
from __future__ import annotations

import math

import numpy as np

from .rng import Pcg32

WINDOW = 120
P_BOTH = 0.1
P_NONE_UPPER = 0.7
MEAN_LEN = 30.0
SD_LEN = 10.0

# cond layout (signals.md)
from .layout import LEFT_LINVEL, LEFT_MASK as MASK_LEFT, LEFT_POS, RIGHT_LINVEL, RIGHT_MASK as MASK_RIGHT, RIGHT_POS  # noqa: E402,F401


MODE_NONE, MODE_BOTH, MODE_SEGMENTS = 0, 1, 2


def draw_window(rng: Pcg32, n: int):
    """(mode, (left start, left length), (right start, right length)) of one window of ``n`` frames, drawn
    from ``rng`` in the contract's order; segments are (0, 0) unless mode is MODE_SEGMENTS."""
    if n <= 0:
        return MODE_NONE, (0, 0), (0, 0)
    u = rng.next_double()
    if u < P_BOTH:
        return MODE_BOTH, (0, 0), (0, 0)
    if u < P_NONE_UPPER:
        return MODE_NONE, (0, 0), (0, 0)
    segs = []
    for _ in range(2):
        length = int(math.floor(MEAN_LEN + SD_LEN * rng.next_gaussian() + 0.5))
        length = min(max(length, 1), n)
        start = int(math.floor(rng.next_double() * (n - length + 1)))
        segs.append((start, length))
    return MODE_SEGMENTS, segs[0], segs[1]


def mask_window(rng: Pcg32, n: int):
    """(left [n], right [n]) float32 masks of one window."""
    left = np.ones(max(n, 0), dtype=np.float32)
    right = np.ones(max(n, 0), dtype=np.float32)
    mode, (ls, ll), (rs, rl) = draw_window(rng, n)
    if mode == MODE_BOTH:
        left[:] = 0.0
        right[:] = 0.0
    elif mode == MODE_SEGMENTS:
        left[ls:ls + ll] = 0.0
        right[rs:rs + rl] = 0.0
    return left, right


def mask_sequence(rng: Pcg32, n: int, window: int = WINDOW):
    """Consecutive windows of ``window`` frames (the last one shorter) from one continuing ``rng``."""
    left = np.ones(n, dtype=np.float32)
    right = np.ones(n, dtype=np.float32)
    for s in range(0, n, window):
        e = min(s + window, n)
        left[s:e], right[s:e] = mask_window(rng, e - s)
    return left, right


def apply_mask(cond: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """Masked copy of an all-tracked ``cond`` [n,69] with ``mask`` [n,2] (left, right; 1 tracked).

    Zeroes a masked controller's position component and sets m; the first tracked frame after a masked one
    gets zero linear velocity, since the velocity needs the previous position (signals.md).
    """
    out = np.array(cond, dtype=np.float32, copy=True)
    mask = np.asarray(mask, dtype=np.float32).reshape(-1, 2) > 0.5
    prev = np.concatenate([np.ones((1, 2), dtype=bool), mask[:-1]], axis=0)
    for k, (pos, lin, col) in enumerate(((LEFT_POS, LEFT_LINVEL, MASK_LEFT), (RIGHT_POS, RIGHT_LINVEL, MASK_RIGHT))):
        out[~mask[:, k], pos] = 0.0
        out[mask[:, k] & ~prev[:, k], lin] = 0.0
        out[:, col] = mask[:, k].astype(np.float32)
    return out
