"""The per-frame canonical (heading) frame of the HMD, Documentation~/signals.md."""
from __future__ import annotations

import numpy as np

from . import rotations as R


def heading_yaw(hmd_rot) -> np.ndarray:
    """Yaw (radians) of the HMD heading for rotations [..., 4]; 0 where the heading vector vanishes.

    The ``- f.y * u`` term keeps the heading defined when looking straight up or down (f horizontal part
    vanishes, but the up vector then points along the view's horizontal direction).
    """
    q = np.asarray(hmd_rot, dtype=np.float64)
    f = R.rotate(q, np.array([0.0, 0.0, 1.0]))
    u = R.rotate(q, np.array([0.0, 1.0, 0.0]))
    hx = f[..., 0] - f[..., 1] * u[..., 0]
    hz = f[..., 2] - f[..., 1] * u[..., 2]
    tiny = np.sqrt(hx * hx + hz * hz) < 1e-9
    return np.where(tiny, 0.0, np.arctan2(hx, hz))


def frame_from_hmd(hmd_pos, hmd_rot):
    """(origin O_t [..., 3], yaw [...], Y_t [..., 4]) of each frame. Non-finite positions give the origin 0
    and non-finite rotations yaw 0 (C# ``CanonicalFrame.FromHmd`` fallbacks)."""
    p = np.asarray(hmd_pos, dtype=np.float64)
    p = np.where(np.all(np.isfinite(p), axis=-1, keepdims=True), p, 0.0)
    yaw = heading_yaw(R.normalize(hmd_rot))
    origin = p * np.array([1.0, 0.0, 1.0])
    return origin, yaw, R.yaw(yaw)


def point_to_canonical(p, origin, yaw_q) -> np.ndarray:
    """``inv(Y_t) * (p - O_t)``; ``origin``/``yaw_q`` broadcast against ``p`` (add joint axes as needed)."""
    return R.rotate(R.conj(yaw_q), np.asarray(p, dtype=np.float64) - origin)


def point_from_canonical(p_c, origin, yaw_q) -> np.ndarray:
    return origin + R.rotate(yaw_q, p_c)


def vector_to_canonical(v, yaw_q) -> np.ndarray:
    return R.rotate(R.conj(yaw_q), v)


def vector_from_canonical(v_c, yaw_q) -> np.ndarray:
    return R.rotate(yaw_q, v_c)


def rotation_to_canonical(q, yaw_q) -> np.ndarray:
    return R.mul(R.conj(yaw_q), q)


def rotation_from_canonical(q_c, yaw_q) -> np.ndarray:
    return R.mul(yaw_q, q_c)
