"""AMASS-style clips (SMPL body joints and rotations, one ``.npz`` per clip) as a retargeting source.

A file holds ``joints`` [N,>=22,3] (global positions of the SMPL joints, the first 22 being the body joints
in SMPL order), ``rotations`` [N,>=22,3] or ``poses`` [N,>=66] (local axis-angle rotations relative to
SMPL's rest pose; entry 0 is the global root orientation), optionally ``trans`` [N,3], and
``mocap_framerate`` or ``fps``. Metres, right-handed, up axis Z (AMASS) or Y. Real AMASS files lack
``joints``: they come from the licensed SMPL body model (Training~/README.md, "AMASS").

The loader only converts axes and builds each joint's global rotation; alignment, our offsets and local
rotations, resampling and the floor are ``retarget.py``'s (``retarget_globals`` and ``finish``).

Reference pose for the alignment: SMPL's rest pose (every rotation zero). Unlike a BVH skeleton it is the
same, known pose for every clip and already a palms-down T-pose facing +Z once in Unity's axes, so no
reference clip or frame has to be picked, and SMPL's joint frames need no guessing: at rest each global
rotation is the identity. Its joint positions are rebuilt from the clip's own bone offsets (the positions
seen in the rest frames of the parents, averaged), so the alignment fits the clip's body shape exactly.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Dict, Optional

import numpy as np

from . import body
from . import retarget
from . import rotations as R
from .skeleton_map import SkeletonMap, load_skeleton_map

SMPL_JOINT_NAMES = (
    "pelvis", "left_hip", "right_hip", "spine1", "left_knee", "right_knee", "spine2", "left_ankle",
    "right_ankle", "spine3", "left_foot", "right_foot", "neck", "left_collar", "right_collar", "head",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow", "left_wrist", "right_wrist",
)
SMPL_PARENTS = (-1, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 9, 9, 12, 13, 14, 16, 17, 18, 19)
NUM_SMPL_BODY = 22
UP_AXES = ("z", "y")

# Joints computed without ``trans`` keep the pelvis still (SMPL turns the body about it); below this spread
# in metres a track counts as still.
STILL_SPREAD = 1e-3

_MIRROR_X = np.diag([-1.0, 1.0, 1.0])
# A proper rotation (-90 degrees about X) taking a right-handed Z-up frame to a right-handed Y-up one.
_Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


@dataclass
class AmassClip:
    """What ``retarget.retarget_globals`` needs, in Unity metres and our joint order."""
    rot: np.ndarray      # [F,22,3,3] global rotations B_j (local frame: SMPL's rest frame in Unity axes)
    pos: np.ndarray      # [F,22,3] global joint positions
    ref_rot: np.ndarray  # [22,3,3] B_j at the rest pose: identity
    ref_pos: np.ndarray  # [22,3] joint positions at the rest pose, pelvis at the origin
    fps: float

    @property
    def num_frames(self) -> int:
        return int(self.pos.shape[0])


def world_to_unity(up: str = "z") -> np.ndarray:
    """The reflection taking the file's right-handed world axes to Unity's: up becomes +Y, then X is
    mirrored (as for BVH), so SMPL's rest pose (Y up, facing +Z, left side at +X) faces +Z with its left
    side at -X."""
    if up not in UP_AXES:
        raise ValueError(f"up axis must be one of {UP_AXES}, not {up!r}")
    return _MIRROR_X @ (_Z_UP_TO_Y_UP if up == "z" else np.eye(3))


def read_arrays(path: str) -> Dict[str, np.ndarray]:
    """The file's arrays checked and trimmed to the 22 body joints: ``joints`` [N,22,3], ``rotations``
    [N,22,3] (axis-angle), ``fps``; ``trans`` is already added to ``joints`` when they were computed
    without it. Raises ValueError naming what is wrong (the dataset build skips and reports the clip)."""
    with np.load(path, allow_pickle=False) as z:
        keys = set(z.files)
        if "joints" not in keys:
            raise ValueError(f"{os.path.basename(path)}: no 'joints' array; AMASS files need joint positions "
                             "computed with the SMPL body model first (Training~/README.md, AMASS)")
        joints = np.asarray(z["joints"], dtype=np.float64)
        if "rotations" in keys:
            rot = np.asarray(z["rotations"], dtype=np.float64)
        elif "poses" in keys:
            rot = np.asarray(z["poses"], dtype=np.float64)
        else:
            raise ValueError(f"{os.path.basename(path)}: neither 'rotations' nor 'poses'")
        trans = np.asarray(z["trans"], dtype=np.float64) if "trans" in keys else None
        fps_key = "mocap_framerate" if "mocap_framerate" in keys else ("fps" if "fps" in keys else None)
        fps = float(np.asarray(z[fps_key]).reshape(-1)[0]) if fps_key else float("nan")
    n = joints.shape[0] if joints.ndim == 3 else -1
    if joints.ndim != 3 or joints.shape[1] < NUM_SMPL_BODY or joints.shape[2] != 3:
        raise ValueError(f"joints must be [N,>=22,3], got {joints.shape}")
    if rot.ndim == 2 and rot.shape[1] >= 3 * NUM_SMPL_BODY:
        rot = rot[:, :3 * NUM_SMPL_BODY].reshape(-1, NUM_SMPL_BODY, 3)
    if rot.ndim != 3 or rot.shape[1] < NUM_SMPL_BODY or rot.shape[2] != 3:
        raise ValueError(f"rotations must be [N,>=22,3] or poses [N,>=66], got {rot.shape}")
    if rot.shape[0] != n or (trans is not None and trans.shape != (n, 3)):
        raise ValueError(f"frame counts differ: joints {joints.shape}, rotations {rot.shape}, "
                         f"trans {None if trans is None else trans.shape}")
    if n < 2:
        raise ValueError(f"{n} frames; at least 2 needed")
    if not (np.isfinite(fps) and fps > 0):
        raise ValueError("no valid 'mocap_framerate' or 'fps'")
    joints, rot = joints[:, :NUM_SMPL_BODY], rot[:, :NUM_SMPL_BODY]
    if not (np.all(np.isfinite(joints)) and np.all(np.isfinite(rot))
            and (trans is None or np.all(np.isfinite(trans)))):
        raise ValueError("non-finite values")
    if trans is not None and np.ptp(joints[:, 0], axis=0).max() < STILL_SPREAD \
            and np.ptp(trans, axis=0).max() >= STILL_SPREAD:
        joints = joints + trans[:, None, :]
    return {"joints": joints, "rotations": rot, "fps": fps}


def smpl_global_rotations(rotvecs: np.ndarray) -> np.ndarray:
    """[F,22,3,3] global rotation matrices from SMPL's local axis-angle rotations (its kinematic tree)."""
    local = R.to_matrix(R.from_rotvec(rotvecs))
    glob = np.empty_like(local)
    for j, p in enumerate(SMPL_PARENTS):
        glob[:, j] = local[:, j] if p < 0 else glob[:, p] @ local[:, j]
    return glob


def rest_pose(rot: np.ndarray, pos: np.ndarray):
    """(identity rotations [22,3,3], positions [22,3]) of the rest pose: every bone offset as seen in its
    parent's frame, averaged over the frames, chained from the pelvis at the origin."""
    parents = body.PARENTS
    par = np.maximum(parents, 0)
    offsets = np.einsum("fjba,fjb->ja", rot[:, par], pos - pos[:, par]) / pos.shape[0]
    ref_pos = np.zeros((body.NUM_JOINTS, 3))
    for j in range(1, body.NUM_JOINTS):
        ref_pos[j] = ref_pos[parents[j]] + offsets[j]
    return np.broadcast_to(np.eye(3), (body.NUM_JOINTS, 3, 3)).copy(), ref_pos


def load_amass_clip(path: str, up: str = "z", skel: Optional[SkeletonMap] = None) -> AmassClip:
    """The clip in Unity's axes with each body joint's global rotation ``B_j = C G_j S`` (``C`` the world
    conversion, ``G_j`` SMPL's global rotation, ``S`` the X mirror that keeps the local frame a rotation)
    and position ``C P_j``, plus its rest pose as the alignment reference."""
    skel = load_skeleton_map("amass") if skel is None else skel
    c = world_to_unity(up)
    arr = read_arrays(path)
    g = smpl_global_rotations(arr["rotations"])
    order = []
    for entry in skel.entries:
        if not isinstance(entry, str) or entry not in SMPL_JOINT_NAMES:
            raise ValueError(f"skeleton {skel.name}: {entry!r} is not an SMPL body joint")
        order.append(SMPL_JOINT_NAMES.index(entry))
    rot = c @ g[:, order] @ _MIRROR_X
    pos = np.einsum("ab,fjb->fja", c, arr["joints"][:, order]) * skel.unit_scale
    ref_rot, ref_pos = rest_pose(rot, pos)
    return AmassClip(rot=rot, pos=pos, ref_rot=ref_rot, ref_pos=ref_pos, fps=arr["fps"])


def retarget_frames(clip: AmassClip):
    """Source-rate (offsets, local_rot, root, source joint positions), as ``retarget.retarget_frames``."""
    return retarget.retarget_globals(clip.rot, clip.pos, clip.ref_rot, clip.ref_pos)


def retarget_amass(clip: AmassClip) -> retarget.Motion:
    """The clip on our body at 60 fps with the floor at y = 0."""
    offsets, local, root, _ = retarget_frames(clip)
    return retarget.finish(offsets, local, root, clip.fps)
