"""The runtime's optional output filter (model.md, decoding step 0b), mirroring the C# ``OneEuroFilter`` and
``SampleFilter``: a One Euro filter (Casiez, Roussel and Vogel, CHI 2012) on every channel of the de-normalised
sample but the contacts, after the foot plant and before the decoder. The pelvis position, the pelvis rotation's
rot6d columns and the eight relative joints are filtered as world quantities and put back into each frame's
canonical frame; the other channels do not depend on the frame and are filtered as they are.

The scalar filter runs in float32 with the C# operation order, so ``one_euro`` matches the C# to float32
rounding (Tests/Golden/filter.txt, written by ``golden_filter``).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import rotations as R
from .layout import CONTACTS, PELVIS_POS, RELATIVE_POSITIONS, TORSO_ROTATIONS, X_DIM

TICK_SECONDS = 1.0 / 60.0
MAX_CUTOFF = 1000.0
MAX_BETA = 1000.0
_F = np.float32
_PI = _F(np.pi)
_FIRST = CONTACTS.stop  # the contacts, before this, are not filtered


@dataclass
class OutputFilter:
    """C# ``OutputFilterSettings``: ``enabled``, ``min_cutoff`` (Hz), ``beta`` (Hz per unit/s),
    ``derivative_cutoff`` (Hz). Off by default; enabled, the defaults are the best trade-off measured (the model
    card, "Output filter")."""
    enabled: bool = False
    min_cutoff: float = 4.0
    beta: float = 20.0
    derivative_cutoff: float = 1.0

    def sanitized(self) -> "OutputFilter":
        """C# ``OutputFilterSettings.Sanitized``: a parameter that is not finite or out of range takes its
        default; cutoffs and beta above their maxima are clamped."""
        d = OutputFilter()

        def cutoff(v, fallback):
            return min(float(v), MAX_CUTOFF) if np.isfinite(v) and v > 0 else fallback

        beta = min(float(self.beta), MAX_BETA) if np.isfinite(self.beta) and self.beta >= 0 else d.beta
        return OutputFilter(bool(self.enabled), cutoff(self.min_cutoff, d.min_cutoff), beta,
                            cutoff(self.derivative_cutoff, d.derivative_cutoff))

    @staticmethod
    def parse(text: str) -> "OutputFilter":
        """``off`` or ``MINCUTOFF,BETA[,DCUTOFF]`` (the CLIs' ``--filter``)."""
        if text.strip().lower() == "off":
            return OutputFilter(enabled=False)
        parts = [float(p) for p in text.split(",")]
        if len(parts) not in (2, 3) or not all(np.isfinite(parts)) or parts[0] <= 0 or parts[1] < 0 \
                or (len(parts) == 3 and parts[2] <= 0):
            raise ValueError(f"--filter must be 'off' or MINCUTOFF,BETA[,DCUTOFF] (cutoffs > 0, beta >= 0), got {text!r}")
        return OutputFilter(True, parts[0], parts[1], parts[2] if len(parts) == 3 else OutputFilter().derivative_cutoff)


def alpha(cutoff, dt):
    """Smoothing factor of a first-order low-pass at ``cutoff`` Hz sampled every ``dt`` s (float32)."""
    tau = _F(1) / (_F(2) * _PI * _F(cutoff))
    return _F(1) / (_F(1) + tau / _F(dt))


def one_euro(values, dt: float = TICK_SECONDS, min_cutoff: float = 1.0, beta: float = 1.0,
             derivative_cutoff: float = 1.0) -> np.ndarray:
    """Filters ``values`` [n] or [n, c] along axis 0 from a fresh state, each channel on its own; float32 out.
    A non-finite sample passes through and restarts its channel, as in C#."""
    v = np.asarray(values, dtype=np.float32)
    squeeze = v.ndim == 1
    v = v.reshape(v.shape[0], -1)
    out = np.empty_like(v)
    prev = np.zeros(v.shape[1], np.float32)
    speed = np.zeros(v.shape[1], np.float32)
    init = np.zeros(v.shape[1], bool)
    dt32, mc, b = _F(dt), _F(min_cutoff), _F(beta)
    ad = alpha(derivative_cutoff, dt)
    with np.errstate(over="ignore", invalid="ignore"):
        for t in range(v.shape[0]):
            x = v[t]
            finite = np.isfinite(x)
            dx = (x - prev) / dt32
            s = ad * dx + (_F(1) - ad) * speed
            cutoff = mc + b * np.abs(s)
            a = _F(1) / (_F(1) + (_F(1) / (_F(2) * _PI * cutoff)) / dt32)
            y = a * x + (_F(1) - a) * prev
            ok = finite & init & np.isfinite(y) & np.isfinite(s)
            y = np.where(ok, y, x)
            s = np.where(ok, s, _F(0))
            out[t] = y
            prev = np.where(finite, y, _F(0))
            speed = np.where(finite, s, _F(0))
            init = finite
    return out[:, 0] if squeeze else out


def _rel_slices():
    return [slice(RELATIVE_POSITIONS + 3 * k, RELATIVE_POSITIONS + 3 * k + 3) for k in range(8)]


def filter_samples(x, origin, yaw, settings: OutputFilter, dt: float = TICK_SECONDS) -> np.ndarray:
    """C# ``SampleFilter.Apply`` over a session's samples x [n,125] in canonical frames (origin [n,3], yaw [n])
    from a fresh state; returns a float64 copy. Off: an unchanged copy."""
    out = np.array(x, dtype=np.float64, copy=True)
    s = settings.sanitized()
    if not s.enabled or out.shape[0] == 0:
        return out
    n = out.shape[0]
    origin = np.asarray(origin, dtype=np.float64).reshape(n, 3)
    origin = np.where(np.isfinite(origin), origin, 0.0)
    yq = R.yaw(np.where(np.isfinite(yaw), yaw, 0.0).reshape(n))
    pel = out[:, PELVIS_POS]
    w = out.copy()
    w[:, PELVIS_POS] = origin + R.rotate(yq, pel)
    r6 = TORSO_ROTATIONS
    w[:, r6:r6 + 3] = R.rotate(yq, out[:, r6:r6 + 3])
    w[:, r6 + 3:r6 + 6] = R.rotate(yq, out[:, r6 + 3:r6 + 6])
    for sl in _rel_slices():
        w[:, sl] = origin + R.rotate(yq, pel + out[:, sl])
    w = w.astype(np.float32).astype(np.float64)  # the C# side holds these as floats
    w[:, _FIRST:] = one_euro(w[:, _FIRST:], dt, s.min_cutoff, s.beta, s.derivative_cutoff)
    inv = R.conj(yq)
    out[:, _FIRST:] = w[:, _FIRST:]
    fp = w[:, PELVIS_POS]
    out[:, PELVIS_POS] = R.rotate(inv, fp - origin)
    out[:, r6:r6 + 3] = R.rotate(inv, w[:, r6:r6 + 3])
    out[:, r6 + 3:r6 + 6] = R.rotate(inv, w[:, r6 + 3:r6 + 6])
    for sl in _rel_slices():
        out[:, sl] = R.rotate(inv, w[:, sl] - fp)
    assert out.shape[1] == X_DIM
    return out
