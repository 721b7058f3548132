"""The 125-float sample ``x`` of Documentation~/model.md: encoding from a ground-truth pose and decoding
with the analytical limb IK. The C# ``PoseDecoder`` is the reference; this mirrors it, vectorised over frames.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, Tuple

import numpy as np

from . import body as B
from . import canonical as C
from . import devices as D
from . import rotations as R
from .smoothing import OutputFilter, filter_samples

# ---- layout (model.md "Sample layout"; one source: layout.py) -------------------------------------------
from .layout import (CONTACT_JOINTS, CONTACTS, END_ROT, END_ROT_JOINTS, PELVIS_POS, REL_POS,  # noqa: E402,F401
                     REL_POS_JOINTS, RELATIVE_POSITIONS, TORSO_ROT, TORSO_ROT_JOINTS, TORSO_ROTATIONS, TWIST,
                     TWIST_JOINTS, TWISTS, WRIST_IN_CTRL, X_DIM)

# Joints whose local rotation comes straight from a rot6d block (the rest come from the IK or are identity);
# the end rotations follow the torso ones, so one table of starts covers both.
_ROT6D_JOINTS = TORSO_ROT_JOINTS + END_ROT_JOINTS
_ROT6D_START = {j: TORSO_ROTATIONS + 6 * i for i, j in enumerate(_ROT6D_JOINTS)}
_REL_START = {j: RELATIVE_POSITIONS + 3 * i for i, j in enumerate(REL_POS_JOINTS)}
_TWIST_START = {j: TWISTS + 2 * i for i, j in enumerate(TWIST_JOINTS)}

# Contact ground truth: a joint moving less than this per 60 Hz frame is in contact.
CONTACT_SPEED_PER_FRAME = 0.01

HMD, LEFT, RIGHT = 0, 1, 2

# C# LimbIK constants: shortest reach (keeps cos(phi) defined) and the degenerate-direction length.
MIN_REACH = 1e-4
DEGENERATE_LENGTH = 1e-6


@dataclass
class LimbSettings:
    """Per-limb IK settings; defaults equal the C# ``LimbSettings.Default`` (arms); ``LEG_DEFAULT`` the legs'."""
    target_weight: float = 1.0     # 0 = the network's wrist, 1 = the controller-derived wrist
    min_bend_degrees: float = 0.0  # bend 0 = straight limb
    max_bend_degrees: float = 175.0
    max_reach: float = 0.9999      # fraction of lu + ll, keeps the limb off the straight singularity
    softness: float = 0.0          # soft reach, fraction of lu + ll (``soft_reach``); legs 0.01

    def sanitized(self, defaults: "LimbSettings" = None) -> "LimbSettings":
        """C# ``LimbSettings.Sanitized(defaults)``: non-finite fields take the defaults' value (``LimbSettings()``
        when None); weight in [0, 1], bends in [0, 180] with the minimum lowered to the maximum, reach in
        [1e-3, 1], softness in [0, MAX_SOFTNESS]."""
        d = LimbSettings() if defaults is None else defaults
        fin = np.isfinite
        w = min(max(self.target_weight, 0.0), 1.0) if fin(self.target_weight) else d.target_weight
        hi = min(max(self.max_bend_degrees, 0.0), 180.0) if fin(self.max_bend_degrees) else d.max_bend_degrees
        lo = min(max(self.min_bend_degrees, 0.0), 180.0) if fin(self.min_bend_degrees) else d.min_bend_degrees
        lo = min(lo, hi)
        reach = min(max(self.max_reach, 1e-3), 1.0) if fin(self.max_reach) else d.max_reach
        soft = min(max(self.softness, 0.0), MAX_SOFTNESS) if fin(self.softness) else d.softness
        return LimbSettings(w, lo, hi, reach, soft)


LEG_SOFTNESS = 0.01  # C# LimbSettings.DefaultLegSoftness
MAX_SOFTNESS = 0.5
LEG_DEFAULT = LimbSettings(softness=LEG_SOFTNESS)


def default_limb_settings(limb: int) -> LimbSettings:
    """C# ``LimbSettings.DefaultFor``: ``LEG_DEFAULT`` for a leg, ``LimbSettings()`` for an arm."""
    return LEG_DEFAULT if limb in (B.LEFT_LEG, B.RIGHT_LEG) else LimbSettings()


@dataclass
class IkSettings:
    """Settings of the four limbs in ``body.LIMBS`` order: left arm, right arm, left leg, right leg, the
    head anchor (C# ``IkSettings.headAnchorWeight``: 1 puts the head joint where the HMD says, 0 is off) and
    the foot plant (C# ``IkSettings.footPlantWeight``, ``plant_feet``) and the output filter (C#
    ``IkSettings.outputFilter``, ``smoothing.filter_samples``), both used by ``decode_session`` only."""
    limbs: Tuple[LimbSettings, ...] = field(default_factory=lambda: tuple(default_limb_settings(i) for i in range(4)))
    head_anchor_weight: float = 1.0
    foot_plant_weight: float = 0.5
    output_filter: "OutputFilter" = field(default_factory=lambda: OutputFilter())

    def sanitized_foot_plant_weight(self) -> float:
        """C# ``IkSettings.SanitizedFootPlantWeight``: non-finite means the default, else clamped to [0, 1]."""
        w = self.foot_plant_weight
        return min(max(w, 0.0), 1.0) if np.isfinite(w) else FOOT_PLANT_DEFAULT_WEIGHT


# Foot plant (model.md, decoding step 0; C# FootPlanter).
FOOT_PLANT_DEFAULT_WEIGHT = 0.5
FOOT_PLANT_RELEASE = 0.20  # m: a planted ankle this far (horizontally) from the network's lets go
_PLANT_ANKLES = CONTACT_JOINTS[:2]  # L_ankle, R_ankle: contact entries 0 and 1 and their relative positions


def plant_feet(x, origin, yaw, weight: float = FOOT_PLANT_DEFAULT_WEIGHT) -> np.ndarray:
    """Frame by frame, the foot plant of model.md (decoding step 0), mirroring the C# ``FootPlanter`` from a
    reset state: each ankle's relative position (horizontal part only) moves toward where the previous frame's
    planted ankle stood in the world, by ``weight`` times the ankle's contact probability. An ankle more than
    ``FOOT_PLANT_RELEASE`` away is released (not pulled), and a frame whose pelvis, ankle or origin is not finite
    leaves that ankle alone and forgets it. x [n,125] de-normalised, origin [n,3], yaw [n]; returns a copy."""
    out = np.array(x, dtype=np.float64, copy=True)
    n = out.shape[0]
    origin = np.asarray(origin, dtype=np.float64).reshape(n, 3)
    yq = R.yaw(np.asarray(yaw, dtype=np.float64).reshape(n))
    w = min(max(weight, 0.0), 1.0) if np.isfinite(weight) else 0.0  # as C# Apply; IkSettings sanitises first
    prev = [None, None]
    for t in range(n):
        pel = out[t, PELVIS_POS]
        for k, j in enumerate(_PLANT_ANKLES):
            s = _REL_START[j]
            rel = out[t, s:s + 3]
            if not (np.all(np.isfinite(rel)) and np.all(np.isfinite(pel)) and np.all(np.isfinite(origin[t]))):
                prev[k] = None
                continue
            if prev[k] is not None and w > 0.0:
                want = R.rotate(R.conj(yq[t]), prev[k] - origin[t]) - pel
                dx, dz = want[0] - rel[0], want[2] - rel[2]
                if dx * dx + dz * dz <= FOOT_PLANT_RELEASE ** 2:
                    c = out[t, k]
                    pull = w * (min(max(c, 0.0), 1.0) if np.isfinite(c) else 0.0)
                    rel[0] += pull * dx
                    rel[2] += pull * dz
            prev[k] = origin[t] + R.rotate(yq[t], pel + rel)
    return out


def head_from_hmd(hmd_pos, hmd_rot, offsets) -> np.ndarray:
    """[n,3] head joint implied by the HMD pose (C# ``HeadAnchor.HeadFromHmd``): the HMD sits at the eyes,
    ``devices.EYE_OFFSET`` in the head joint's frame, scaled by the body's height over the nominal height."""
    scale = B.height(np.asarray(offsets, dtype=np.float64)) / D.NOMINAL_HEIGHT
    pos = np.asarray(hmd_pos, dtype=np.float64).reshape(-1, 3)
    rot = R.normalize(np.asarray(hmd_rot, dtype=np.float64).reshape(-1, 4))
    return pos - R.rotate(rot, D.EYE_OFFSET * scale)


def _as_devices(devices):
    d = np.asarray(devices, dtype=np.float64)
    return d[..., 0:3], R.normalize(d[..., 3:7])


def contacts_from_positions(joints) -> np.ndarray:
    """[n,4] ground-truth contacts (1/0) of L_ankle, R_ankle, L_foot, R_foot from joints [n,22,3]: the joint
    moved less than 1 cm since the previous frame. Frame 0 has no previous frame and copies frame 1."""
    p = np.asarray(joints, dtype=np.float64)[:, CONTACT_JOINTS, :]
    n = p.shape[0]
    out = np.zeros((n, 4))
    if n >= 2:
        step = np.linalg.norm(p[1:] - p[:-1], axis=-1)
        out[1:] = step < CONTACT_SPEED_PER_FRAME
        out[0] = out[1]
    elif n == 1:
        out[0] = 1.0
    return out


def twist_axis(offsets, j: int) -> np.ndarray:
    """Rest axis of joint ``j``'s twist: its main child's offset direction."""
    o = np.asarray(offsets, dtype=np.float64)[B.MAIN_CHILD[j]]
    return o / np.linalg.norm(o)


def encode(local_rot, root_pos, offsets, devices, contacts) -> np.ndarray:
    """Ground truth -> x [n,125] (float64).

    local_rot [n,22,4] (entry 0 = the pelvis' global rotation), root_pos [n,3], offsets [22,3],
    devices [n,3,7] (world position + quaternion of HMD, left, right controller), contacts [n,4].
    """
    local_rot = R.normalize(local_rot)
    offsets = np.asarray(offsets, dtype=np.float64)
    n = local_rot.shape[0]
    pos, glob = B.fk(offsets, root_pos, local_rot)
    dpos, drot = _as_devices(devices)
    origin, _, yq = C.frame_from_hmd(dpos[:, HMD], drot[:, HMD])
    iy = R.conj(yq)
    x = np.zeros((n, X_DIM))
    x[:, CONTACTS] = np.asarray(contacts, dtype=np.float64)
    x[:, PELVIS_POS] = R.rotate(iy, pos[:, 0] - origin)
    for j in _ROT6D_JOINTS:
        q = R.mul(iy, glob[:, 0]) if j == 0 else local_rot[:, j]
        s = _ROT6D_START[j]
        x[:, s:s + 6] = R.to_rot6d(q)
    for j in REL_POS_JOINTS:
        s = _REL_START[j]
        x[:, s:s + 3] = R.rotate(iy, pos[:, j] - pos[:, 0])
    for side, wrist in ((LEFT, 20), (RIGHT, 21)):
        s = 103 + 3 * (side - 1)
        x[:, s:s + 3] = R.rotate(R.conj(drot[:, side]), pos[:, wrist] - dpos[:, side])
    for j in TWIST_JOINTS:
        th = R.twist_angle(local_rot[:, j], twist_axis(offsets, j))
        s = _TWIST_START[j]
        x[:, s] = np.cos(th)
        x[:, s + 1] = np.sin(th)
    return x


# ---- decoding --------------------------------------------------------------------------------------------

def _chord(lu, ll, bend_degrees):
    # parent-child distance at a given bend (law of cosines with the interior angle pi - bend)
    return float(np.sqrt(max(lu * lu + ll * ll + 2.0 * lu * ll * np.cos(np.radians(bend_degrees)), 0.0)))


def reach_limits(lu: float, ll: float, settings: LimbSettings):
    """``[max(|lu-ll|, 1e-4, chord(maxBend)), min((lu+ll) * maxReach, chord(minBend))]`` as C# ReachLimits."""
    return _sanitized_reach_limits(lu, ll, settings.sanitized())


def _sanitized_reach_limits(lu: float, ll: float, s: LimbSettings):
    """``reach_limits`` for settings that are already sanitised (C# SanitizedReachLimits)."""
    lo = max(abs(lu - ll), MIN_REACH, _chord(lu, ll, s.max_bend_degrees))
    hi = min((lu + ll) * s.max_reach, _chord(lu, ll, s.min_bend_degrees))
    return lo, hi


def soft_reach(dist, max_reach, soft_length):
    """C# ``LimbIK.SoftReach``: ``dist`` up to ``max_reach - w``, then ``max_reach - w + w (1 - exp((max_reach - w
    - dist) / w))`` (slope 1 there, approaching ``max_reach``); w = ``soft_length`` <= 0 returns ``dist``."""
    dist = np.asarray(dist, dtype=np.float64)
    w = float(soft_length)
    if not (w > 0.0) or not np.isfinite(w):
        return dist
    start = max_reach - w
    eased = start + w * (1.0 - np.exp(np.minimum(start - dist, 0.0) / w))
    return np.where(dist > start, eased, dist)


def _unit_or(v, fallback, eps):
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    ok = np.isfinite(n) & (n >= eps)
    return np.where(ok, v / np.where(ok, n, 1.0), fallback), ok


def solve_limb(p_a, g_parent, offsets, limb: int, mid_target, child_target, g_pole, settings: LimbSettings):
    """Orbit refinement of one limb (model.md step 4, C# ``LimbIK.RefinePositions``), vectorised over frames:
    the mid joint on the circle of bone-length-preserving positions closest to the predicted ``mid_target``.
    Returns (mid', child') in world space; ``decode`` turns them into swing/twist rotations (step 5).
    ``g_pole`` is the world bend direction used when the predicted mid joint lies on the parent-child axis.
    Non-finite targets are replaced by the straight rest limb (C# fallback); the reach's upper end wins
    when the limits cross."""
    a, b, c = B.LIMBS[limb]
    lu = float(np.linalg.norm(offsets[b]))
    ll = float(np.linalg.norm(offsets[c]))
    rest = R.rotate(g_parent, offsets[b] / lu)
    p_a = np.asarray(p_a, dtype=np.float64)
    child_target = np.asarray(child_target, dtype=np.float64)
    mid_target = np.asarray(mid_target, dtype=np.float64)
    bad = ~np.all(np.isfinite(child_target), axis=-1, keepdims=True)
    child_target = np.where(bad, p_a + rest * (lu + ll), child_target)
    bad = ~np.all(np.isfinite(mid_target), axis=-1, keepdims=True)
    mid_target = np.where(bad, p_a + rest * lu, mid_target)
    st = settings.sanitized()
    lo, hi = _sanitized_reach_limits(lu, ll, st)
    d = child_target - p_a
    dist = np.linalg.norm(d, axis=-1)
    u, _ = _unit_or(d, rest, DEGENERATE_LENGTH)
    r = np.maximum(np.minimum(np.maximum(soft_reach(dist, hi, st.softness * (lu + ll)), lo), hi), MIN_REACH)
    cos_phi = np.clip((lu * lu + r * r - ll * ll) / (2.0 * lu * r), -1.0, 1.0) if lu > 0 else np.ones_like(r)
    sin_phi = np.sqrt(np.maximum(1.0 - cos_phi * cos_phi, 0.0))
    w = mid_target - p_a
    perp = w - np.sum(w * u, axis=-1, keepdims=True) * u
    pole = g_pole - np.sum(g_pole * u, axis=-1, keepdims=True) * u
    pole, _ = _unit_or(pole, R.any_perpendicular(u), DEGENERATE_LENGTH)
    v, _ = _unit_or(perp, pole, DEGENERATE_LENGTH)
    mid = p_a + lu * (u * cos_phi[..., None] + v * sin_phi[..., None])
    child = p_a + r[..., None] * u
    return mid, child


def _twist_theta(x, j):
    s = _TWIST_START[j]
    return np.arctan2(x[:, s + 1], x[:, s])


def _swing_twist_rotation(g_parent, offset, target_vec, theta):
    l = R.rotate(R.conj(g_parent), target_vec)
    return R.normalize(R.mul(R.from_to(offset, l), R.from_axis_angle(offset, theta)))


def decode(x, devices, masks, offsets, ik_settings: IkSettings = None) -> Dict[str, np.ndarray]:
    """x [n,125] (de-normalised), devices [n,3,7] world poses, masks [n,2] (1 = controller tracked),
    offsets [22,3] -> dict(positions [n,22,3], local_rot [n,22,4], global_rot [n,22,4], contacts [n,4],
    root_pos [n,3]). The canonical frame is the HMD's (signals.md); see ``decode_in_frame``."""
    return _decode_with_devices(x, devices, masks, offsets, ik_settings, plant=False)


def decode_session(x, devices, masks, offsets, ik_settings: IkSettings = None) -> Dict[str, np.ndarray]:
    """What the runtime's ``BodyTracker`` does with one session's samples: the foot plant (``plant_feet``,
    stateful over the frames, reset at frame 0), the output filter when the settings enable it
    (``smoothing.filter_samples``, also reset at frame 0), then ``decode``. Arguments as for ``decode``."""
    if ik_settings is None:
        ik_settings = IkSettings()
    return _decode_with_devices(x, devices, masks, offsets, ik_settings, plant=True)


def _decode_with_devices(x, devices, masks, offsets, ik_settings, plant: bool):
    """``decode_in_frame`` with the canonical frames and head targets of the HMD poses, after the foot plant
    when ``plant`` (and the settings' weight) asks for it."""
    dpos, drot = _as_devices(devices)
    origin, yaw, _ = C.frame_from_hmd(dpos[:, HMD], drot[:, HMD])
    w = ik_settings.sanitized_foot_plant_weight() if plant and ik_settings is not None else 0.0
    if w > 0.0:
        x = plant_feet(x, origin, yaw, w)
    if plant and ik_settings is not None and ik_settings.output_filter.sanitized().enabled:
        x = filter_samples(x, origin, yaw, ik_settings.output_filter)
    head = head_from_hmd(dpos[:, HMD], drot[:, HMD], offsets)
    return decode_in_frame(x, origin, yaw, dpos[:, 1:3], drot[:, 1:3], masks, offsets, ik_settings, head)


def decode_in_frame(x, origin, yaw, ctrl_pos, ctrl_rot, masks, offsets, ik_settings: IkSettings = None,
                    head_target=None):
    """The C# ``PoseDecoder.Decode`` signature: canonical frames (origin [n,3], yaw [n]), controller poses
    ctrl_pos [n,2,3], ctrl_rot [n,2,4] (left, right), masks [n,2], optional head_target [n,3] (the head joint
    from the HMD, ``head_from_hmd``; None: no head anchor). Fallbacks as in C#: non-finite x entries
    count as 0 (zero rot6d blocks decode to identity); a controller with a non-finite pose counts as masked;
    a non-finite head target anchors nothing; contacts are clamped to [0, 1]."""
    if ik_settings is None:
        ik_settings = IkSettings()
    x = np.nan_to_num(np.asarray(x, dtype=np.float64), nan=0.0, posinf=0.0, neginf=0.0)
    offsets = np.asarray(offsets, dtype=np.float64)
    n = x.shape[0]
    origin = np.asarray(origin, dtype=np.float64).reshape(n, 3)
    yq = R.yaw(np.asarray(yaw, dtype=np.float64).reshape(n))
    cpos = np.asarray(ctrl_pos, dtype=np.float64).reshape(n, 2, 3)
    crot = R.normalize(np.asarray(ctrl_rot, dtype=np.float64).reshape(n, 2, 4))
    masks = np.asarray(masks, dtype=np.float64).reshape(n, 2)

    local = R.identity((n, B.NUM_JOINTS))
    for j in _ROT6D_JOINTS:
        s = _ROT6D_START[j]
        local[:, j] = R.from_rot6d(x[:, s:s + 6])
    local[:, 0] = R.mul(yq, local[:, 0])
    p0 = origin + R.rotate(yq, x[:, PELVIS_POS])

    # Torso (and the limbs' roots) by FK; limb rotations are still identity, so only their parents are valid.
    pos, glob = B.fk(offsets, p0, local)
    # Head anchor (model.md step 2b): the torso moves so that its head meets the HMD's; the legs keep their
    # targets, so the knees take up the difference instead of the feet leaving (or entering) the floor.
    p0_legs = p0
    w_head = ik_settings.head_anchor_weight
    w_head = min(max(w_head, 0.0), 1.0) if np.isfinite(w_head) else 1.0
    if head_target is not None and w_head > 0.0:
        delta = np.asarray(head_target, dtype=np.float64).reshape(n, 3) - pos[:, 15]
        delta = np.where(np.all(np.isfinite(delta), axis=-1, keepdims=True), delta, 0.0)
        p0 = p0 + w_head * delta
        pos = pos + (w_head * delta)[:, None, :]  # a root translation moves every joint alike

    for limb, (a, b, c) in enumerate(B.LIMBS):
        st = ik_settings.limbs[limb].sanitized(default_limb_settings(limb))
        pa = B.PARENTS[a]
        base = p0 if limb in (B.LEFT_ARM, B.RIGHT_ARM) else p0_legs
        mid_t = base + R.rotate(yq, x[:, _REL_START[b]:_REL_START[b] + 3])
        child_t = base + R.rotate(yq, x[:, _REL_START[c]:_REL_START[c] + 3])
        if limb in (B.LEFT_ARM, B.RIGHT_ARM):
            k = 0 if limb == B.LEFT_ARM else 1
            s = 103 + 3 * k
            ctrl_t = cpos[:, k] + R.rotate(crot[:, k], x[:, s:s + 3])
            ok = (masks[:, k] > 0.5) & np.all(np.isfinite(cpos[:, k]), axis=-1) & \
                np.all(np.isfinite(np.asarray(ctrl_rot, dtype=np.float64).reshape(n, 2, 4)[:, k]), axis=-1)
            w = st.target_weight * ok
            child_t = np.where(w[:, None] > 0, child_t + w[:, None] * (ctrl_t - child_t), child_t)
            g_pole = R.rotate(glob[:, pa], np.array([0.0, 0.0, -1.0]))
        else:
            g_pole = R.rotate(glob[:, 0], np.array([0.0, 0.0, 1.0]))
        mid, child = solve_limb(pos[:, a], glob[:, pa], offsets, limb, mid_t, child_t, g_pole, st)
        local[:, a] = _swing_twist_rotation(glob[:, pa], offsets[b], mid - pos[:, a], _twist_theta(x, a))
        g_a = R.mul(glob[:, pa], local[:, a])
        local[:, b] = _swing_twist_rotation(g_a, offsets[c], child - mid, _twist_theta(x, b))

    pos, glob = B.fk(offsets, p0, local)
    return dict(positions=pos, local_rot=local, global_rot=glob, contacts=np.clip(x[:, CONTACTS], 0.0, 1.0),
                root_pos=p0)
