"""BVH motion files: parsing and forward kinematics in the file's own space (units, right-handed axes).

Handles any rotation channel order per joint, position channels on any joint (Bandai puts them on every
joint; they then replace the OFFSET), and End Sites (kept as extra leaf nodes, named ``<parent>_end``).
Conversion to Unity's axes and to our body happens in ``retarget.py``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Dict, List, Optional

import numpy as np

_AXIS_INDEX = {"X": 0, "Y": 1, "Z": 2}


@dataclass
class BvhJoint:
    name: str
    parent: int
    offset: np.ndarray  # (3,) in file units
    channels: List[str] = field(default_factory=list)
    channel_start: int = 0  # column of the first channel in a motion row
    is_end_site: bool = False


@dataclass
class BvhClip:
    joints: List[BvhJoint]
    frame_time: float
    motion: np.ndarray  # (frames, channels) float64

    @property
    def num_frames(self) -> int:
        return int(self.motion.shape[0])

    @property
    def fps(self) -> float:
        return 1.0 / self.frame_time

    def index(self, name: str) -> int:
        for i, j in enumerate(self.joints):
            if j.name == name:
                return i
        raise KeyError(f"BVH joint {name!r} not found")

    def names(self) -> List[str]:
        return [j.name for j in self.joints]


def parse_bvh_text(text: str) -> BvhClip:
    head, sep, motion_text = text.partition("MOTION")
    if not sep:
        raise ValueError("BVH without a MOTION section")
    tokens = head.split()
    joints: List[BvhJoint] = []
    stack: List[int] = []
    pending: Optional[BvhJoint] = None
    n_channels = 0
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if tok in ("ROOT", "JOINT"):
            pending = BvhJoint(name=tokens[i + 1], parent=stack[-1] if stack else -1, offset=np.zeros(3))
            i += 2
        elif tok == "End":  # "End Site"
            parent = stack[-1]
            pending = BvhJoint(name=joints[parent].name + "_end", parent=parent, offset=np.zeros(3), is_end_site=True)
            i += 2
        elif tok == "{":
            joints.append(pending)
            stack.append(len(joints) - 1)
            i += 1
        elif tok == "}":
            stack.pop()
            i += 1
        elif tok == "OFFSET":
            joints[stack[-1]].offset = np.array([float(t) for t in tokens[i + 1:i + 4]])
            i += 4
        elif tok == "CHANNELS":
            count = int(tokens[i + 1])
            j = joints[stack[-1]]
            j.channels = tokens[i + 2:i + 2 + count]
            j.channel_start = n_channels
            n_channels += count
            i += 2 + count
        else:
            i += 1  # HIERARCHY and anything unknown
    frames, frame_time = 0, 1.0 / 30.0
    rest = motion_text
    for _ in range(2):
        line, _, rest = rest.lstrip().partition("\n")
        key, _, value = line.partition(":")
        if key.strip().lower() == "frames":
            frames = int(value)
        elif key.strip().lower() == "frame time":
            frame_time = float(value)
    flat = np.array(rest.split(), dtype=np.float64)
    if n_channels == 0:
        raise ValueError("BVH without channels")
    usable = (flat.size // n_channels) * n_channels
    motion = flat[:usable].reshape(-1, n_channels)
    if frames and motion.shape[0] > frames:
        motion = motion[:frames]
    if not np.all(np.isfinite(motion)):
        motion = np.nan_to_num(motion, nan=0.0, posinf=0.0, neginf=0.0)
    return BvhClip(joints=joints, frame_time=frame_time if frame_time > 0 else 1.0 / 30.0, motion=motion)


def load_bvh(path: str) -> BvhClip:
    with open(path, encoding="utf-8", errors="replace") as f:
        return parse_bvh_text(f.read())


def axis_rotation(axis: int, radians: np.ndarray) -> np.ndarray:
    """Right-handed rotation matrices about a coordinate axis, shape (..., 3, 3)."""
    c, s = np.cos(radians), np.sin(radians)
    m = np.zeros(radians.shape + (3, 3))
    a, b = [(1, 2), (2, 0), (0, 1)][axis]
    m[..., axis, axis] = 1.0
    m[..., a, a] = c
    m[..., b, b] = c
    m[..., a, b] = -s
    m[..., b, a] = s
    return m


def local_transforms(clip: BvhClip, motion: Optional[np.ndarray] = None):
    """Per joint local rotation (F, J, 3, 3) and translation (F, J, 3).

    BVH composes the rotation channels in the order listed, each about the parent's axes as rotated by the
    previous ones: R = R_c0 * R_c1 * R_c2 acting on column vectors.
    """
    motion = clip.motion if motion is None else motion
    f = motion.shape[0]
    nj = len(clip.joints)
    rot = np.broadcast_to(np.eye(3), (f, nj, 3, 3)).copy()
    trans = np.broadcast_to(np.zeros(3), (f, nj, 3)).copy()
    for k, j in enumerate(clip.joints):
        trans[:, k] = j.offset
        r = None
        for c, name in enumerate(j.channels):
            col = motion[:, j.channel_start + c]
            axis = _AXIS_INDEX[name[0].upper()]
            if name.lower().endswith("position"):
                trans[:, k, axis] = col
            elif name.lower().endswith("rotation"):
                m = axis_rotation(axis, np.radians(col))
                r = m if r is None else r @ m
        if r is not None:
            rot[:, k] = r
    return rot, trans


def forward_kinematics(clip: BvhClip, motion: Optional[np.ndarray] = None):
    """Global rotations (F, J, 3, 3) and positions (F, J, 3) of every node (End Sites included)."""
    rot, trans = local_transforms(clip, motion)
    g_rot = np.empty_like(rot)
    g_pos = np.empty_like(trans)
    for k, j in enumerate(clip.joints):
        if j.parent < 0:
            g_rot[:, k] = rot[:, k]
            g_pos[:, k] = trans[:, k]
        else:
            p = j.parent
            g_rot[:, k] = g_rot[:, p] @ rot[:, k]
            g_pos[:, k] = g_pos[:, p] + np.einsum("fij,fj->fi", g_rot[:, p], trans[:, k])
    return g_rot, g_pos
