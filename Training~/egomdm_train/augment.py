"""Body-scale augmentation (Documentation~/body-model.md): new proportions for an existing motion.

Local rotations stay as they are, so bone directions are unchanged; the root translation follows the leg
length so that feet keep (roughly) their contact with the ground, and the floor is re-levelled afterwards.
"""
from __future__ import annotations

import numpy as np

from . import body
from .retarget import Motion, level_floor

HEIGHT_RANGE = (1.05, 1.95)
GROUP_RANGE = (0.9, 1.1)

# Offsets scaled together; left and right share a factor so the body stays symmetric.
GROUPS = {
    "legs": (4, 5, 7, 8, 10, 11),
    "arms": (18, 19, 20, 21),
    "spine": (3, 6, 9),
    "neck_head": (12, 15),
    "width": (1, 2, 13, 14, 16, 17),
}
_LEG_CHAIN = (1, 4, 7)  # hip offset (its vertical part matters too), thigh, shin


def leg_length(offsets: np.ndarray) -> float:
    return float(sum(np.linalg.norm(offsets[j]) for j in _LEG_CHAIN))


def scaled_offsets(offsets: np.ndarray, target_height: float, group_factors: dict) -> np.ndarray:
    """Offsets with per-group factors applied, then one overall factor so that the height is exact."""
    out = np.array(offsets, dtype=np.float64)
    for name, joints in GROUPS.items():
        out[list(joints)] *= group_factors.get(name, 1.0)
    # height = rest span + a fixed margin, so the span alone scales
    span = body.height(out) - body.HEIGHT_MARGIN
    if not np.isfinite(span) or span <= 1e-6:
        return np.array(offsets, dtype=np.float64)
    return out * ((target_height - body.HEIGHT_MARGIN) / span)


def random_body(offsets: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    target = rng.uniform(*HEIGHT_RANGE)
    factors = {name: rng.uniform(*GROUP_RANGE) for name in GROUPS}
    return scaled_offsets(offsets, target, factors)


def apply_body(motion: Motion, new_offsets: np.ndarray) -> Motion:
    """The same motion on another body: root translation times the leg-length ratio, floor re-levelled."""
    old = leg_length(motion.offsets)
    ratio = leg_length(new_offsets) / old if old > 1e-6 else 1.0
    root = motion.root * ratio
    return Motion(offsets=np.array(new_offsets, dtype=np.float64), local_rot=motion.local_rot.copy(),
                  root=level_floor(new_offsets, motion.local_rot, root), fps=motion.fps)


def augment(motion: Motion, rng: np.random.Generator) -> Motion:
    return apply_body(motion, random_body(motion.offsets, rng))
