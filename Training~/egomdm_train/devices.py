"""Synthetic HMD and controller poses from a body motion (what the headset and controllers would report).

HMD: the eyes' midpoint, a fixed offset in the head joint's frame; controllers: the grip point, a fixed
offset in the wrist frame, with the wrist's rotation. The offsets scale with the body's height, because a
small person's head and hands are small too. Output layout [F,3,7]: device (head, left, right) x
(pos xyz, quat xyzw), world space.
"""
from __future__ import annotations

from typing import Optional

import numpy as np

from . import body
from . import rotations as R

HEAD, LEFT, RIGHT = 0, 1, 2
NOMINAL_HEIGHT = 1.70  # height at which the offsets below apply unscaled
EYE_OFFSET = np.array([0.0, 0.08, 0.09])         # head frame: up and forward
GRIP_OFFSETS = (np.array([-0.08, -0.03, 0.0]),   # left wrist frame: along the hand, towards the palm
                np.array([0.08, -0.03, 0.0]))    # right
_J_HEAD, _J_LWRIST, _J_RWRIST = 15, 20, 21


def synthesize(joints: np.ndarray, glob_rot: np.ndarray, offsets: np.ndarray,
               noise_std: float = 0.0, rng: Optional[np.random.Generator] = None) -> np.ndarray:
    """Device poses [F,3,7] from FK joint positions [F,22,3] and global rotations [F,22,4].

    ``noise_std`` adds Gaussian position noise (metres) per device and frame; rotations stay exact.
    """
    s = body.height(offsets) / NOMINAL_HEIGHT
    f = joints.shape[0]
    out = np.empty((f, 3, 7))
    for d, (j, off) in enumerate(((_J_HEAD, EYE_OFFSET), (_J_LWRIST, GRIP_OFFSETS[0]), (_J_RWRIST, GRIP_OFFSETS[1]))):
        q = R.normalize(glob_rot[:, j])
        out[:, d, :3] = joints[:, j] + R.rotate(q, off * s)
        out[:, d, 3:] = q
    if noise_std > 0.0:
        rng = np.random.default_rng(0) if rng is None else rng
        out[:, :, :3] += rng.normal(0.0, noise_std, size=(f, 3, 3))
    return out
