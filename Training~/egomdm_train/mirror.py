"""Left-right mirror augmentation, applied to the cached cond and x as a signed permutation.

Mirroring a motion in the plane x = 0 (``p -> M p`` with ``M = diag(-1, 1, 1)``, rotations ``R -> M R M``,
i.e. quaternion (x, -y, -z, w), and every left joint trading places with its right twin) gives another valid
motion: a left-handed version of the same performance. Each block of the condition and of the sample x is
equivariant under it (the canonical frame's yaw flips sign with it), so the mirrored arrays are the original
ones with entries swapped and negated, and training can mirror a window for free instead of storing a second
cache:

- positions and linear velocities: ``(-x, y, z)``;
- angular velocities (pseudo-vectors): ``(x, -y, -z)``;
- rot6d (columns c0, c1 of R): ``c0 -> (x, -y, -z)``, ``c1 -> (-x, y, z)``;
- twist angles about a limb axis: cos kept, sin negated (the axis mirrors to the twin's axis);
- left/right blocks (controllers, contacts, limb joints, bone lengths) swap.

It holds exactly when the body and the device offsets are mirror-symmetric (``devices.GRIP_OFFSETS`` are;
a body's offsets mirror with ``mirror_offsets``); ``tests/test_mirror.py`` checks the permutation against
the cond and x computed from a motion mirrored in pose space.
"""
from __future__ import annotations

import numpy as np

from . import body as B
from . import sample as S
from .layout import COND_DIM

# Left/right twins of the 22 joints (the rest map to themselves).
JOINT_TWIN = np.arange(B.NUM_JOINTS)
for _l, _r in ((1, 2), (4, 5), (7, 8), (10, 11), (13, 14), (16, 17), (18, 19), (20, 21)):
    JOINT_TWIN[_l], JOINT_TWIN[_r] = _r, _l

_POS = (-1.0, 1.0, 1.0)
_ANG = (1.0, -1.0, -1.0)
_ROT6D = (1.0, -1.0, -1.0, -1.0, 1.0, 1.0)


def _build(dim, blocks):
    """blocks: (dest_start, src_start, signs) triples -> (source index, sign) per destination entry."""
    src = np.arange(dim)
    sign = np.ones(dim, dtype=np.float32)
    for d, s, sg in blocks:
        for k, v in enumerate(sg):
            src[d + k] = s + k
            sign[d + k] = v
    return src, sign


def _cond_map():
    blocks = [(0, 0, _POS), (3, 3, _ROT6D), (9, 9, _POS), (12, 12, _ANG)]  # HMD
    left, right = (15, 33), (24, 39)  # (rot6d + angular velocity start, position + velocity start)
    for dst, src in ((left, right), (right, left)):
        blocks += [(dst[0], src[0], _ROT6D), (dst[0] + 6, src[0] + 6, _ANG),
                   (dst[1], src[1], _POS), (dst[1] + 3, src[1] + 3, _POS)]
    blocks += [(45, 46, (1.0,)), (46, 45, (1.0,))]
    # body: height, then bone lengths L_1..L_21 (entry 47 + j is L_j)
    blocks += [(47 + j, 47 + int(JOINT_TWIN[j]), (1.0,)) for j in range(1, B.NUM_JOINTS)]
    return _build(COND_DIM, blocks)


def _x_map():
    blocks = [(0, 1, (1.0,)), (1, 0, (1.0,)), (2, 3, (1.0,)), (3, 2, (1.0,)), (4, 4, _POS)]
    for j in S._ROT6D_JOINTS:
        blocks.append((S._ROT6D_START[j], S._ROT6D_START[int(JOINT_TWIN[j])], _ROT6D))
    for j in S.REL_POS_JOINTS:
        blocks.append((S._REL_START[j], S._REL_START[int(JOINT_TWIN[j])], _POS))
    blocks += [(103, 106, _POS), (106, 103, _POS)]
    for j in S.TWIST_JOINTS:
        blocks.append((S._TWIST_START[j], S._TWIST_START[int(JOINT_TWIN[j])], (1.0, -1.0)))
    return _build(S.X_DIM, blocks)


COND_SOURCE, COND_SIGN = _cond_map()
X_SOURCE, X_SIGN = _x_map()


def mirror_cond(cond: np.ndarray) -> np.ndarray:
    """[..., 69] -> the condition of the mirrored motion (an unmasked or a masked cond alike)."""
    return np.asarray(cond)[..., COND_SOURCE] * COND_SIGN


def mirror_x(x: np.ndarray) -> np.ndarray:
    """[..., 125] -> the sample of the mirrored motion."""
    return np.asarray(x)[..., X_SOURCE] * X_SIGN


def mirror_offsets(offsets: np.ndarray) -> np.ndarray:
    """[..., 22, 3] -> the mirrored body's offsets (twins swapped, x negated)."""
    o = np.asarray(offsets)[..., JOINT_TWIN, :]
    return o * np.asarray(_POS, dtype=o.dtype)
