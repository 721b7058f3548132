"""The 22-joint body of Documentation~/body-model.md: joint table, metric groups, FK, bone lengths, height."""
from __future__ import annotations

import numpy as np

from . import rotations as R

NUM_JOINTS = 22

JOINT_NAMES = (
    "pelvis", "L_hip", "R_hip", "spine1", "L_knee", "R_knee", "spine2", "L_ankle", "R_ankle", "spine3",
    "L_foot", "R_foot", "neck", "L_collar", "R_collar", "head", "L_shoulder", "R_shoulder", "L_elbow",
    "R_elbow", "L_wrist", "R_wrist",
)
JOINT_INDEX = {n: i for i, n in enumerate(JOINT_NAMES)}

PARENTS = np.array([-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19], dtype=np.int64)
# -1 marks leaves.
MAIN_CHILD = np.array([3, 4, 5, 6, 7, 8, 9, 10, 11, 12, -1, -1, 15, 16, 17, -1, 18, 19, 20, 21, -1, -1],
                      dtype=np.int64)

_X, _Y, _Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)
_NX, _NY = (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0)
_ZERO = (0.0, 0.0, 0.0)
# Rest direction of each joint's main child and the frame hint (zero for leaves).
REST_DIRECTION = np.array([
    _Y, _NY, _NY, _Y, _NY, _NY, _Y, _Z, _Z, _Y, _ZERO, _ZERO, _Y, _NX, _X, _ZERO, _NX, _X, _NX, _X, _ZERO, _ZERO,
])
FRAME_HINT = np.array([
    _Z, _Z, _Z, _Z, _Z, _Z, _Z, _Y, _Y, _Z, _ZERO, _ZERO, _Z, _Z, _Z, _ZERO, _Z, _Z, _Z, _Z, _ZERO, _ZERO,
])

UPPER = (0, 3, 6, 9, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21)
LOWER = (1, 2, 4, 5, 7, 8, 10, 11)
HANDS = (20, 21)
ROOT = (0,)

# (parent, mid, child) of the limbs solved by the analytical IK.
LIMBS = ((16, 18, 20), (17, 19, 21), (1, 4, 7), (2, 5, 8))
LEFT_ARM, RIGHT_ARM, LEFT_LEG, RIGHT_LEG = 0, 1, 2, 3

HUMANOID_BONES = (
    "Hips", "LeftUpperLeg", "RightUpperLeg", "Spine", "LeftLowerLeg", "RightLowerLeg", "Chest", "LeftFoot",
    "RightFoot", "UpperChest", "LeftToes", "RightToes", "Neck", "LeftShoulder", "RightShoulder", "Head",
    "LeftUpperArm", "RightUpperArm", "LeftLowerArm", "RightLowerArm", "LeftHand", "RightHand",
)

# Extra height above the head joint and below the toe joints (body-model.md).
HEIGHT_MARGIN = 0.10


def rest_direction_of_child(j: int) -> np.ndarray:
    """Rest direction of ``j``'s offset if ``j`` is its parent's main child, else None."""
    p = PARENTS[j]
    if p < 0 or MAIN_CHILD[p] != j:
        return None
    return REST_DIRECTION[p]


def fk(offsets, root_pos, local_rot):
    """Forward kinematics: ``G_j = G_parent * q_j``, ``P_j = P_parent + G_parent * o_j``.

    offsets [22,3] (o_0 ignored), root_pos [..., 3], local_rot [..., 22, 4] (local_rot[..., 0] is the root's
    global rotation). Returns (positions [..., 22, 3], global rotations [..., 22, 4]).
    """
    offsets = np.asarray(offsets, dtype=np.float64)
    root_pos = np.asarray(root_pos, dtype=np.float64)
    local_rot = R.normalize(local_rot)
    lead = local_rot.shape[:-2]
    pos = np.empty(lead + (NUM_JOINTS, 3))
    glob = np.empty(lead + (NUM_JOINTS, 4))
    pos[..., 0, :] = root_pos
    glob[..., 0, :] = local_rot[..., 0, :]
    for j in range(1, NUM_JOINTS):
        p = PARENTS[j]
        glob[..., j, :] = R.mul(glob[..., p, :], local_rot[..., j, :])
        pos[..., j, :] = pos[..., p, :] + R.rotate(glob[..., p, :], offsets[j])
    return pos, glob


def bone_lengths(offsets) -> np.ndarray:
    """[22] lengths |o_j| (entry 0 is 0)."""
    L = np.linalg.norm(np.asarray(offsets, dtype=np.float64), axis=-1)
    L[..., 0] = 0.0
    return L


def rest_positions(offsets) -> np.ndarray:
    """Joint positions of the T-pose with the pelvis at the origin."""
    pos, _ = fk(offsets, np.zeros(3), R.identity((NUM_JOINTS,)))
    return pos


def height(offsets) -> float:
    p = rest_positions(offsets)
    return float(p[15, 1] - min(p[10, 1], p[11, 1]) + HEIGHT_MARGIN)


def body_features(offsets) -> np.ndarray:
    """The 22 body floats of the condition vector: height, then L_1 .. L_21."""
    out = np.empty(NUM_JOINTS)
    out[0] = height(offsets)
    out[1:] = bone_lengths(offsets)[1:]
    return out


def offsets_from_lengths(lengths, side_offsets) -> np.ndarray:
    """Offsets whose main children lie along their rest directions with the given lengths [22]; the joints
    that are not a main child (hips, collars) take ``side_offsets`` [22,3] rows unchanged."""
    lengths = np.asarray(lengths, dtype=np.float64)
    side = np.asarray(side_offsets, dtype=np.float64)
    out = side.copy()
    out[0] = 0.0
    for j in range(1, NUM_JOINTS):
        d = rest_direction_of_child(j)
        if d is not None:
            out[j] = lengths[j] * d
    return out


def default_offsets() -> np.ndarray:
    """A plausible adult (~1.70 m) in the T-pose, for tests and tools; not the C# Default verbatim."""
    o = np.zeros((NUM_JOINTS, 3))
    o[1] = (-0.09, -0.08, 0.0)
    o[2] = (0.09, -0.08, 0.0)
    o[3] = (0.0, 0.12, 0.0)
    o[4] = (0.0, -0.43, 0.0)
    o[5] = (0.0, -0.43, 0.0)
    o[6] = (0.0, 0.14, 0.0)
    o[7] = (0.0, -0.42, 0.0)
    o[8] = (0.0, -0.42, 0.0)
    o[9] = (0.0, 0.06, 0.0)
    o[10] = (0.0, 0.0, 0.13)
    o[11] = (0.0, 0.0, 0.13)
    o[12] = (0.0, 0.22, 0.0)
    o[13] = (-0.07, 0.12, 0.0)
    o[14] = (0.07, 0.12, 0.0)
    o[15] = (0.0, 0.10, 0.0)
    o[16] = (-0.11, 0.0, 0.0)
    o[17] = (0.11, 0.0, 0.0)
    o[18] = (-0.26, 0.0, 0.0)
    o[19] = (0.26, 0.0, 0.0)
    o[20] = (-0.25, 0.0, 0.0)
    o[21] = (0.25, 0.0, 0.0)
    return o
