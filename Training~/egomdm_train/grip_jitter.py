"""Grip jitter (config ``devices.grip_jitter``): each training clip's synthetic controllers held at a grip point
displaced and turned from the nominal one (``devices.GRIP_OFFSETS``), by a draw per clip and per hand.

Why: training synthesises every controller at one fixed grip point in the wrist frame, but a real OpenXR grip
pose sits centimetres from it and turned, and differs between runtimes and hands (Documentation~/controllers.md:
the grip point is known to about 2 cm along the hand and 1 cm across, the grip's turn to 10-20 degrees, and a
wrong offset costs about 0.8 cm of hand error per cm and 1.6 cm per 15 degrees). A model that has seen a spread
of grips learns to read the wrist from the controller through the offset it predicts (x's wrist-in-controller
entries) instead of assuming the nominal one.

The draw, per clip c and hand k, from ``np.random.default_rng([seed, 0x6219, c])``: a displacement uniform in
[-position_cm, position_cm] cm along each wrist-frame axis, and a turn by an angle uniform in
[0, rotation_deg] degrees about a uniformly random axis. The controller becomes ``p' = p + R dp``,
``R' = R dR`` (R the wrist's, dp in the wrist frame); the clip's condition is recomputed from the jittered
devices (``signals.compute_cond``) and x's wrist-in-controller entries become ``inv(dR) (w - dp)``, so the wrist
in the world stays where it was. Off (both ranges 0, the default) leaves every array untouched.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Tuple

import numpy as np

from . import rotations as R
from . import signals
from .layout import BODY, WRIST_IN_CONTROLLER

_STREAM = 0x6219


@dataclass
class GripJitterConfig:
    position_cm: float = 0.0   # displacement range per wrist-frame axis, cm (0 = off)
    rotation_deg: float = 0.0  # largest turn, degrees (0 = off)

    @property
    def enabled(self) -> bool:
        return self.position_cm > 0.0 or self.rotation_deg > 0.0

    def validate(self) -> None:
        for name, v, top in (("position_cm", self.position_cm, 20.0), ("rotation_deg", self.rotation_deg, 90.0)):
            if not (np.isfinite(v) and 0.0 <= v <= top):
                raise ValueError(f"devices.grip_jitter.{name} must be in [0, {top}], got {v}")


def draw(seed: int, clip: int, cfg: GripJitterConfig) -> Tuple[np.ndarray, np.ndarray]:
    """(dp [2,3] metres, dq [2,4] xyzw) of one clip, left hand then right."""
    rng = np.random.default_rng([int(seed), _STREAM, int(clip)])
    dp = rng.uniform(-1.0, 1.0, size=(2, 3)) * cfg.position_cm / 100.0
    axis = rng.normal(size=(2, 3))
    axis /= np.maximum(np.linalg.norm(axis, axis=1, keepdims=True), 1e-12)
    angle = np.radians(rng.uniform(0.0, 1.0, size=2) * cfg.rotation_deg)
    dq = np.concatenate([axis * np.sin(angle / 2)[:, None], np.cos(angle / 2)[:, None]], axis=1)
    return dp, dq


def jitter_devices(devices: np.ndarray, dp: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """Device poses [F,3,7] with both controllers (devices 1, 2) moved to the jittered grip; the HMD unchanged."""
    out = np.array(devices, dtype=np.float64, copy=True)
    for k in range(2):
        q = R.normalize(out[:, 1 + k, 3:])
        out[:, 1 + k, :3] = out[:, 1 + k, :3] + R.rotate(q, np.broadcast_to(dp[k], q.shape[:-1] + (3,)))
        out[:, 1 + k, 3:] = R.normalize(R.mul(q, np.broadcast_to(dq[k], q.shape)))
    return out


def jitter_x(x: np.ndarray, dp: np.ndarray, dq: np.ndarray) -> np.ndarray:
    """x [F,125] with the wrists' positions in their controllers' frames for the jittered grips."""
    out = np.array(x, dtype=np.float64, copy=True)
    for k in range(2):
        s = WRIST_IN_CONTROLLER + 3 * k
        w = out[:, s:s + 3]
        out[:, s:s + 3] = R.rotate(R.conj(np.broadcast_to(dq[k], w.shape[:-1] + (4,))), w - dp[k])
    return out


def apply(cond: np.ndarray, x: np.ndarray, devices: np.ndarray, clip_start, clip_len, clips: Iterable[int],
          cfg: GripJitterConfig, seed: int) -> int:
    """Jitters the grips of ``clips`` in place in ``cond`` and ``x`` (the cache's arrays, unmasked), from the
    cache's device poses. Returns the number of clips changed (0 when ``cfg`` is off: nothing is touched)."""
    cfg.validate()
    if not cfg.enabled:
        return 0
    n = 0
    for c in clips:
        s, L = int(clip_start[c]), int(clip_len[c])
        if L == 0:
            continue
        dp, dq = draw(seed, c, cfg)
        dev = jitter_devices(devices[s:s + L], dp, dq)
        cond[s:s + L] = signals.compute_cond(dev, np.asarray(cond[s, BODY], dtype=np.float64)).astype(cond.dtype)
        x[s:s + L] = jitter_x(x[s:s + L], dp, dq).astype(x.dtype)
        n += 1
    return n
