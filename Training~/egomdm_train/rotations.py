"""Batched rotation math on numpy arrays, float64, in the conventions of Documentation~/body-model.md.

Quaternions are (..., 4) arrays laid out x, y, z, w (Unity's layout) with Hamilton algebra: ``mul(a, b)``
applies ``b`` first. Vectors are rotated as ``q * v * conj(q)``. Matrices are (..., 3, 3) with the rotated
basis vectors as columns (``m[..., :, k] = q * e_k``). Every function broadcasts over leading axes and
returns finite values for degenerate input (documented per function) so data errors never become NaNs.
"""
from __future__ import annotations

import numpy as np

IDENTITY = np.array([0.0, 0.0, 0.0, 1.0])
# Below this length a rot6d column or a direction counts as degenerate (C# Rotation.DegenerateLength).
DEGENERATE_LENGTH = 1e-6


def _f64(a) -> np.ndarray:
    return np.asarray(a, dtype=np.float64)


def identity(shape=()) -> np.ndarray:
    q = np.zeros(tuple(shape) + (4,))
    q[..., 3] = 1.0
    return q


def normalize(q) -> np.ndarray:
    """Unit quaternion; identity where the input is zero or not finite (the C# NormalizeSafe fallback)."""
    q = _f64(q)
    n2 = np.sum(q * q, axis=-1, keepdims=True)
    ok = np.isfinite(n2) & (n2 > 1e-20)
    safe = np.where(ok, q, IDENTITY)
    return safe / np.sqrt(np.where(ok, n2, 1.0))


def normalize_vec(v, fallback=None, eps: float = 1e-12) -> np.ndarray:
    """Unit vector; ``fallback`` (default zero) where shorter than ``eps``."""
    v = _f64(v)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = n > eps
    fb = np.zeros(3) if fallback is None else _f64(fallback)
    return np.where(ok, v / np.where(ok, n, 1.0), fb)


def mul(a, b) -> np.ndarray:
    a, b = _f64(a), _f64(b)
    ax, ay, az, aw = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bx, by, bz, bw = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack([
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ], axis=-1)


def conj(q) -> np.ndarray:
    q = _f64(q)
    return q * np.array([-1.0, -1.0, -1.0, 1.0])


inverse = conj  # unit quaternions only


def rotate(q, v) -> np.ndarray:
    """``q * v * conj(q)`` for unit ``q``."""
    q, v = _f64(q), _f64(v)
    u = q[..., :3]
    t = 2.0 * np.cross(u, v)
    return v + q[..., 3:4] * t + np.cross(u, t)


def dot(a, b) -> np.ndarray:
    return np.sum(_f64(a) * _f64(b), axis=-1)


def angle_between(a, b) -> np.ndarray:
    """Rotation angle (radians, 0..pi) of ``conj(a) * b``; sign of the quaternions does not matter."""
    d = np.clip(np.abs(dot(normalize(a), normalize(b))), 0.0, 1.0)
    return 2.0 * np.arccos(d)


# ---- matrices -----------------------------------------------------------------------------------------

def to_matrix(q) -> np.ndarray:
    q = normalize(q)
    x, y, z, w = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    m = np.empty(q.shape[:-1] + (3, 3))
    m[..., 0, 0] = 1 - 2 * (y * y + z * z)
    m[..., 0, 1] = 2 * (x * y - z * w)
    m[..., 0, 2] = 2 * (x * z + y * w)
    m[..., 1, 0] = 2 * (x * y + z * w)
    m[..., 1, 1] = 1 - 2 * (x * x + z * z)
    m[..., 1, 2] = 2 * (y * z - x * w)
    m[..., 2, 0] = 2 * (x * z - y * w)
    m[..., 2, 1] = 2 * (y * z + x * w)
    m[..., 2, 2] = 1 - 2 * (x * x + y * y)
    return m


def from_matrix(m) -> np.ndarray:
    """Shepperd's method: picks the largest of w, x, y, z first so no branch divides by a small number."""
    m = _f64(m)
    m00, m11, m22 = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    tr = m00 + m11 + m22
    cand = np.stack([tr, m00, m11, m22], axis=-1)
    k = np.argmax(cand, axis=-1)
    q = np.empty(m.shape[:-2] + (4,))
    # case w largest
    s = np.sqrt(np.maximum(1.0 + tr, 1e-30)) * 2.0
    qw = np.stack([(m[..., 2, 1] - m[..., 1, 2]) / s, (m[..., 0, 2] - m[..., 2, 0]) / s,
                   (m[..., 1, 0] - m[..., 0, 1]) / s, 0.25 * s], axis=-1)
    s = np.sqrt(np.maximum(1.0 + m00 - m11 - m22, 1e-30)) * 2.0
    qx = np.stack([0.25 * s, (m[..., 0, 1] + m[..., 1, 0]) / s, (m[..., 0, 2] + m[..., 2, 0]) / s,
                   (m[..., 2, 1] - m[..., 1, 2]) / s], axis=-1)
    s = np.sqrt(np.maximum(1.0 + m11 - m00 - m22, 1e-30)) * 2.0
    qy = np.stack([(m[..., 0, 1] + m[..., 1, 0]) / s, 0.25 * s, (m[..., 1, 2] + m[..., 2, 1]) / s,
                   (m[..., 0, 2] - m[..., 2, 0]) / s], axis=-1)
    s = np.sqrt(np.maximum(1.0 + m22 - m00 - m11, 1e-30)) * 2.0
    qz = np.stack([(m[..., 0, 2] + m[..., 2, 0]) / s, (m[..., 1, 2] + m[..., 2, 1]) / s, 0.25 * s,
                   (m[..., 1, 0] - m[..., 0, 1]) / s], axis=-1)
    kk = k[..., None]
    q = np.where(kk == 0, qw, np.where(kk == 1, qx, np.where(kk == 2, qy, qz)))
    return normalize(q)


# ---- rot6d (signals.md: first two matrix columns, column 0 then column 1) -------------------------------

def to_rot6d(q) -> np.ndarray:
    m = to_matrix(q)
    return np.concatenate([m[..., :, 0], m[..., :, 1]], axis=-1)


def rot6d_to_matrix(r6, eps: float = DEGENERATE_LENGTH) -> np.ndarray:
    """Gram-Schmidt (model.md step 1); identity where a column degenerates (shorter than ``eps``)."""
    r6 = _f64(r6)
    c0, c1 = r6[..., 0:3], r6[..., 3:6]
    n0 = np.linalg.norm(c0, axis=-1, keepdims=True)
    ok0 = np.isfinite(n0) & (n0 > eps)
    a1 = np.where(ok0, c0 / np.where(ok0, n0, 1.0), 0.0)
    p = c1 - np.sum(a1 * c1, axis=-1, keepdims=True) * a1
    n1 = np.linalg.norm(p, axis=-1, keepdims=True)
    ok = ok0 & np.isfinite(n1) & (n1 > eps)
    a2 = np.where(ok, p / np.where(ok, n1, 1.0), 0.0)
    a3 = np.cross(a1, a2)
    m = np.stack([a1, a2, a3], axis=-1)
    return np.where(ok[..., None], m, np.eye(3))


def from_rot6d(r6) -> np.ndarray:
    return from_matrix(rot6d_to_matrix(r6))


# ---- axis-angle, rotation vectors -----------------------------------------------------------------------

def from_axis_angle(axis, angle) -> np.ndarray:
    """Rotation of ``angle`` radians about ``axis`` (normalised here; identity for a zero axis)."""
    axis = _f64(axis)
    angle = _f64(angle)
    n = np.linalg.norm(axis, axis=-1, keepdims=True)
    ok = n > 1e-12
    u = np.where(ok, axis / np.where(ok, n, 1.0), 0.0)
    h = 0.5 * angle[..., None]
    q = np.concatenate([u * np.sin(h), np.cos(h) * np.ones_like(n)], axis=-1)
    return np.where(ok, q, IDENTITY)


def to_axis_angle(q):
    """(unit axis, angle in [0, pi]) of the shortest equivalent rotation; axis +X for the identity."""
    q = normalize(q)
    q = np.where(q[..., 3:4] < 0, -q, q)
    v = q[..., :3]
    s = np.linalg.norm(v, axis=-1)
    angle = 2.0 * np.arctan2(s, q[..., 3])
    ok = s > 1e-12
    axis = np.where(ok[..., None], v / np.where(ok, s, 1.0)[..., None], np.array([1.0, 0.0, 0.0]))
    return axis, angle


def to_rotvec(q) -> np.ndarray:
    axis, angle = to_axis_angle(q)
    return axis * angle[..., None]


def from_rotvec(r) -> np.ndarray:
    r = _f64(r)
    angle = np.linalg.norm(r, axis=-1)
    return from_axis_angle(r, angle)


# ---- interpolation and construction ---------------------------------------------------------------------

def slerp(a, b, t) -> np.ndarray:
    """Shortest-arc spherical interpolation; falls back to normalised lerp when the inputs nearly coincide."""
    a, b = normalize(a), normalize(b)
    t = _f64(t)[..., None] if np.ndim(t) else _f64(t)
    d = np.sum(a * b, axis=-1, keepdims=True)
    b = np.where(d < 0, -b, b)
    d = np.abs(d)
    theta = np.arccos(np.clip(d, -1.0, 1.0))
    st = np.sin(theta)
    near = st < 1e-6
    safe = np.where(near, 1.0, st)
    wa = np.where(near, 1.0 - t, np.sin((1.0 - t) * theta) / safe)
    wb = np.where(near, t, np.sin(t * theta) / safe)
    return normalize(wa * a + wb * b)


def any_perpendicular(v) -> np.ndarray:
    """A unit vector perpendicular to ``v``: ``cross(v, e)`` normalised, ``e`` the basis axis of ``v``'s
    smallest absolute component (ties X, then Y, then Z); +X for a zero ``v``. Same rule as the C#
    ``Rotation.AnyPerpendicular``, so degenerate IK cases agree on both sides."""
    v = _f64(v)
    a = np.abs(v)
    ax, ay, az = a[..., 0:1], a[..., 1:2], a[..., 2:3]
    e = np.where((ax <= ay) & (ax <= az), np.array([1.0, 0.0, 0.0]),
                 np.where(ay <= az, np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])))
    return normalize_vec(np.cross(v, e), fallback=np.array([1.0, 0.0, 0.0]))


def from_to(a, b) -> np.ndarray:
    """Minimal rotation taking direction ``a`` onto direction ``b``. Identity when aligned or when either is
    zero; a half turn about ``any_perpendicular(a)`` when antiparallel."""
    a, b = np.broadcast_arrays(_f64(a), _f64(b))
    zero = (np.linalg.norm(a, axis=-1, keepdims=True) < DEGENERATE_LENGTH) | \
        (np.linalg.norm(b, axis=-1, keepdims=True) < DEGENERATE_LENGTH)
    a = normalize_vec(a)
    b = normalize_vec(b)
    d = np.sum(a * b, axis=-1, keepdims=True)
    c = np.cross(a, b)
    q = np.concatenate([c, 1.0 + d], axis=-1)
    anti = d < -1.0 + 1e-6
    half = np.concatenate([any_perpendicular(a), np.zeros_like(d)], axis=-1)
    q = np.where(anti, half, q)
    q = np.where(zero, IDENTITY, q)
    return normalize(q)


def swing_twist(q, axis):
    """Decomposes ``q = swing * twist`` with ``twist`` about unit ``axis`` (model.md); twist is the
    identity when ``q``'s vector part is perpendicular to the axis and ``w`` is 0 (a pure half-turn swing)."""
    q = normalize(q)
    n = normalize_vec(axis)
    proj = np.sum(q[..., :3] * n, axis=-1, keepdims=True) * n
    t = np.concatenate([proj, q[..., 3:4]], axis=-1)
    twist = normalize(t)  # identity fallback when t vanishes (half turn perpendicular to n)
    swing = mul(q, conj(twist))
    return swing, twist


def twist_angle(q, axis) -> np.ndarray:
    """``2 atan2(v.n, w)`` of the twist part (radians, in (-2pi, 2pi]; cos/sin are what the model uses)."""
    q = normalize(q)
    n = normalize_vec(axis)
    return 2.0 * np.arctan2(np.sum(q[..., :3] * n, axis=-1), q[..., 3])


def yaw(angle) -> np.ndarray:
    """Rotation by ``angle`` about +Y: ``yaw(a) * (0,0,1) = (sin a, 0, cos a)``."""
    h = 0.5 * _f64(angle)
    z = np.zeros_like(h)
    return np.stack([z, np.sin(h), z, np.cos(h)], axis=-1)


def frame(a, h) -> np.ndarray:
    """body-model.md ``Frame(a, h)``: columns ``e_a``, ``e_h`` (h made perpendicular to a), ``e_a x e_h``.
    Degenerate ``h`` (parallel to ``a`` or zero) uses ``any_perpendicular(e_a)``; a degenerate ``a`` gives
    the identity (as the C# ``Rotation.Frame``)."""
    a = _f64(a)
    bad_a = ~(np.linalg.norm(a, axis=-1, keepdims=True) >= DEGENERATE_LENGTH)
    ea = normalize_vec(a, fallback=np.array([1.0, 0.0, 0.0]))
    h = _f64(h)
    p = h - np.sum(h * ea, axis=-1, keepdims=True) * ea
    n = np.linalg.norm(p, axis=-1, keepdims=True)
    ok = n >= DEGENERATE_LENGTH
    eh = np.where(ok, p / np.where(ok, n, 1.0), any_perpendicular(ea))
    m = np.stack([ea, eh, np.cross(ea, eh)], axis=-1)
    return np.where(bad_a[..., None], np.eye(3), m)
