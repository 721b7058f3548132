"""Body augmentation (Documentation~/body-model.md): new proportions, and a new posture, for an existing motion.

Body scale: local rotations stay as they are, so bone directions are unchanged; the root translation follows
the leg length so that feet keep (roughly) their contact with the ground, and the floor is re-levelled.

Posture: a constant forward (or backward) bend of the spine, with the neck and head turned back so the gaze
stays where it was. Why: the training styles all stand upright, and a model trained on them puts the pelvis
under the head; on the held-out ``elderly`` style that left a 5.7 cm forward bias of the pelvis and knees
(regression baseline, canonical frame), nearly all of its error there. A stooped body lowers and advances the
head relative to the feet, which the HMD and the body height do show.

Stance: both hips turned outward about the pelvis's forward axis by the same angle, the ankles turned back so
each foot keeps its orientation, the floor re-levelled. Why: every training clip stands and walks with the
feet under the hips (Bandai: walks, waves, raises; CMU: two dances), so a model trained on them never puts the
feet apart; a wide stance lowers the head for the body's height, which the HMD and the body scale show. But
so does a stoop, and a model trained with both confused them: off by default (STANCE_PROBABILITY).
"""
from __future__ import annotations

import numpy as np

from . import body
from . import rotations as R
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

POSTURE_PROBABILITY = 0.5          # share of scaled variants that also get a spine bend
SPINE_BEND_RANGE = (-10.0, 35.0)   # degrees over spine1..spine3: slight extension to a pronounced stoop
_SPINE = (3, 6, 9)
_NECK_HEAD = (12, 15)
_LATERAL = np.array([1.0, 0.0, 0.0])  # +X of the parent frame: a positive angle bends towards +Z (forward)

# Off: tried in a dataset-v3 cache at 0.5, it taught the model to read a low HMD as a wide stance, and the
# stooped held-out `elderly` got one (LPE 5.16 -> 9.71 cm) while `martial` did not gain (Training~/README.md).
STANCE_PROBABILITY = 0.0           # share of scaled variants that also get a wider stance
STANCE_RANGE = (0.0, 20.0)         # degrees each hip turns outward: 20 puts the ankles about 0.8 m apart
_FORWARD = np.array([0.0, 0.0, 1.0])  # +Z of the pelvis frame; a positive angle swings a leg towards +X
_HIP_KNEE_ANKLE = ((1, 4, 7, -1.0), (2, 5, 8, 1.0))  # left leg outward is -X, right is +X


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


def bend_spine(motion: Motion, degrees: float) -> Motion:
    """The motion with the spine bent forward by ``degrees`` (shared by spine1..3, about each parent's lateral
    axis) and the same angle taken back by the neck and head, so the head's orientation is nearly unchanged;
    pelvis and legs are untouched, the floor is re-levelled."""
    a = np.deg2rad(degrees)
    q = motion.local_rot.copy()
    for j in _SPINE:
        q[:, j] = R.mul(R.from_axis_angle(_LATERAL, a / len(_SPINE)), q[:, j])
    for j in _NECK_HEAD:
        q[:, j] = R.mul(R.from_axis_angle(_LATERAL, -a / len(_NECK_HEAD)), q[:, j])
    return Motion(offsets=np.array(motion.offsets, dtype=np.float64), local_rot=q,
                  root=level_floor(motion.offsets, q, motion.root.copy()), fps=motion.fps)


def widen_stance(motion: Motion, degrees: float) -> Motion:
    """The motion with each hip turned ``degrees`` outward about the pelvis's forward axis, and each ankle
    turned back by the same rotation seen from the ankle, so the feet keep their orientation relative to the
    pelvis; pelvis and upper body are untouched, the floor is re-levelled (which lowers the body)."""
    q = motion.local_rot.copy()
    for hip, knee, ankle, side in _HIP_KNEE_ANKLE:
        turn = R.from_axis_angle(_FORWARD, side * np.deg2rad(degrees))
        chain = R.mul(q[:, hip], q[:, knee])                # the ankle's parent frame relative to the pelvis
        q[:, hip] = R.mul(turn, q[:, hip])
        # new ankle = chain^-1 turn^-1 chain ankle: the foot's rotation relative to the pelvis is unchanged
        q[:, ankle] = R.mul(R.mul(R.conj(chain), R.mul(R.conj(turn), chain)), q[:, ankle])
    return Motion(offsets=np.array(motion.offsets, dtype=np.float64), local_rot=q,
                  root=level_floor(motion.offsets, q, motion.root.copy()), fps=motion.fps)


def augment(motion: Motion, rng: np.random.Generator) -> Motion:
    """A scaled body; with probability POSTURE_PROBABILITY a bent spine (angle uniform in SPINE_BEND_RANGE);
    with probability STANCE_PROBABILITY (0: off) a wider stance (angle uniform in STANCE_RANGE)."""
    out = apply_body(motion, random_body(motion.offsets, rng))
    if rng.random() < POSTURE_PROBABILITY:
        out = bend_spine(out, rng.uniform(*SPINE_BEND_RANGE))
    if STANCE_PROBABILITY > 0 and rng.random() < STANCE_PROBABILITY:  # off draws nothing: dataset-v2 as built
        out = widen_stance(out, rng.uniform(*STANCE_RANGE))
    return out
