"""The 69-float condition vector per frame (Documentation~/signals.md), vectorised over a whole clip."""
from __future__ import annotations

from typing import Optional

import numpy as np

from . import canonical
from . import rotations as R

from .layout import COND_DIM  # noqa: F401 (re-exported)

DT = 1.0 / 60.0


def angular_velocity(q_now: np.ndarray, q_prev: np.ndarray, dt: float = DT) -> np.ndarray:
    """World angular velocity (rad/s) of ``R_t * conj(R_{t-1})`` taken along the shortest arc."""
    d = R.mul(R.normalize(q_now), R.conj(R.normalize(q_prev)))
    d = np.where(d[..., 3:4] < 0, -d, d)
    s = np.linalg.norm(d[..., :3], axis=-1, keepdims=True)
    ok = s >= 1e-12
    angle = 2.0 * np.arctan2(s, d[..., 3:4])
    axis = d[..., :3] / np.where(ok, s, 1.0)
    return np.where(ok, axis * angle / dt, 0.0)


def compute_cond(devices: np.ndarray, body_features: np.ndarray, tracked: Optional[np.ndarray] = None,
                 reset: Optional[np.ndarray] = None, dt: float = DT, dtype=np.float32) -> np.ndarray:
    """cond [F,69] float32 from device poses [F,3,7] (pos, quat xyzw), the 22 body floats and
    optional ``tracked`` [F,3] (position valid; default all) and ``reset`` [F] (velocities restart; frame 0
    always does). An untracked controller gets a zero position component and m = 0."""
    dev = np.asarray(devices, dtype=np.float64)
    f = dev.shape[0]
    pos = dev[..., :3]
    rot = R.normalize(dev[..., 3:])
    tr = np.ones((f, 3), dtype=bool) if tracked is None else np.asarray(tracked).astype(bool).reshape(f, 3)
    rs = np.zeros(f, dtype=bool) if reset is None else np.asarray(reset).astype(bool).reshape(f).copy()
    if f:
        rs[0] = True
    origin, _, yq = canonical.frame_from_hmd(pos[:, 0], rot[:, 0])
    yq3 = yq[:, None, :]
    p_c = canonical.point_to_canonical(pos, origin[:, None, :], yq3)
    r6 = R.to_rot6d(canonical.rotation_to_canonical(rot, yq3))
    prev_pos = np.concatenate([pos[:1], pos[:-1]], axis=0)
    prev_rot = np.concatenate([rot[:1], rot[:-1]], axis=0)
    prev_tr = np.concatenate([tr[:1], tr[:-1]], axis=0)
    lin = canonical.vector_to_canonical((pos - prev_pos) / dt, yq3)
    lin_ok = (~rs)[:, None] & tr & prev_tr
    lin = np.where(lin_ok[..., None], lin, 0.0)
    ang = canonical.vector_to_canonical(angular_velocity(rot, prev_rot, dt), yq3)
    ang = np.where((~rs)[:, None, None], ang, 0.0)

    out = np.zeros((f, COND_DIM))
    out[:, 0:3] = p_c[:, 0]
    out[:, 3:9] = r6[:, 0]
    out[:, 9:12] = lin[:, 0]
    out[:, 12:15] = ang[:, 0]
    out[:, 15:21] = r6[:, 1]
    out[:, 21:24] = ang[:, 1]
    out[:, 24:30] = r6[:, 2]
    out[:, 30:33] = ang[:, 2]
    for k, base in ((1, 33), (2, 39)):
        m = tr[:, k][:, None]
        out[:, base:base + 3] = np.where(m, p_c[:, k], 0.0)
        out[:, base + 3:base + 6] = np.where(m, lin[:, k], 0.0)
    out[:, 45] = tr[:, 1]
    out[:, 46] = tr[:, 2]
    out[:, 47:69] = np.asarray(body_features, dtype=np.float64).reshape(22)
    return out.astype(dtype)
