"""BVH motion files: parsing and forward kinematics in the file's own space (units, right-handed axes).

Handles any rotation channel order per joint, position channels on any joint (Bandai puts them on every
joint; they then replace the OFFSET), and End Sites (kept as extra leaf nodes, named ``<parent>_end``).
Conversion to Unity's axes and to our body happens in ``retarget.py``. A malformed file raises
``BvhFormatError`` naming the file and line (``parse_bvh_text`` lists what is refused); the command-line tools
print it as one line.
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
    warnings: List[str] = field(default_factory=list)  # what the parser accepted with a warning (a cut-off motion)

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


class BvhFormatError(ValueError):
    """A BVH file this parser refuses: the message names the file and, where there is one, the line."""

    def __init__(self, source: str, line: Optional[int], message: str):
        self.source, self.line, self.reason = source, line, message
        super().__init__(f"{source}:{line}: {message}" if line else f"{source}: {message}")


_CHANNEL_KINDS = ("position", "rotation")


def _valid_channel(name: str) -> bool:
    return len(name) > 1 and name[0].upper() in _AXIS_INDEX and name[1:].lower() in _CHANNEL_KINDS


def parse_bvh_text(text: str, source: str = "<BVH text>") -> BvhClip:
    """Parses a BVH; anything malformed raises ``BvhFormatError`` naming ``source`` and the line.

    Refused: an empty file, a hierarchy that is cut off or unbalanced, OFFSET/CHANNELS without their numbers,
    unknown channel names, a missing or non-positive ``Frames``/``Frame Time``, a motion row with more or fewer
    values than the hierarchy declares channels, non-numeric or non-finite values, more rows than ``Frames``.
    Kept with a warning (``BvhClip.warnings``): a motion that ends before ``Frames`` rows, as a recording cut
    off while it was written; the rows present are kept, an incomplete last row is dropped.
    """
    lines = text.split("\n")
    if not text.strip():
        raise BvhFormatError(source, None, "empty file: not a BVH")
    tokens = [(tok, n) for n, line in enumerate(lines, 1) for tok in line.split()]

    def err(line, message):
        return BvhFormatError(source, line, message)

    def number(k: int, what: str, kind=float):
        if k >= len(tokens):
            raise err(tokens[-1][1], f"file ends where {what} should follow")
        tok, n = tokens[k]
        try:
            v = kind(tok)
        except ValueError:
            raise err(n, f"{what}: {tok!r} is not a number") from None
        if not np.isfinite(v):
            raise err(n, f"{what}: {tok!r} is not a finite number")
        return v

    if tokens[0][0] != "HIERARCHY":
        raise err(tokens[0][1], f"a BVH starts with HIERARCHY, not {tokens[0][0][:40]!r}")
    joints: List[BvhJoint] = []
    stack: List[int] = []
    pending: Optional[BvhJoint] = None
    n_channels = 0
    motion_line = None
    i = 1
    while i < len(tokens):
        tok, n = tokens[i]
        if tok in ("ROOT", "JOINT"):
            if tok == "ROOT" and (stack or joints):
                raise err(n, "a second ROOT (this parser reads one skeleton)")
            if tok == "JOINT" and not stack:
                raise err(n, "JOINT outside the ROOT's braces")
            if i + 1 >= len(tokens) or tokens[i + 1][0] in ("{", "}"):
                raise err(n, f"{tok} without a name")
            pending = BvhJoint(name=tokens[i + 1][0], parent=stack[-1] if stack else -1, offset=np.zeros(3))
            i += 2
        elif tok == "End":  # "End Site"
            if not stack:
                raise err(n, "End Site outside the ROOT's braces")
            parent = stack[-1]
            pending = BvhJoint(name=joints[parent].name + "_end", parent=parent, offset=np.zeros(3), is_end_site=True)
            i += 2
        elif tok == "{":
            if pending is None:
                raise err(n, "'{' without a ROOT, JOINT or End Site before it")
            joints.append(pending)
            stack.append(len(joints) - 1)
            pending = None
            i += 1
        elif tok == "}":
            if not stack:
                raise err(n, "'}' without a matching '{'")
            stack.pop()
            i += 1
        elif tok == "OFFSET":
            if not stack:
                raise err(n, "OFFSET outside a joint")
            joints[stack[-1]].offset = np.array([number(i + 1 + c, "OFFSET") for c in range(3)])
            i += 4
        elif tok == "CHANNELS":
            if not stack:
                raise err(n, "CHANNELS outside a joint")
            count = number(i + 1, "CHANNELS count", int)
            names = [t for t, _ in tokens[i + 2:i + 2 + count]]
            bad = [t for t in names if not _valid_channel(t)]
            if count < 0 or len(names) < count or bad:
                raise err(n, f"CHANNELS {count} needs {count} channel names (Xposition .. Zrotation), "
                             f"found {' '.join(names[:count]) or 'none'}")
            j = joints[stack[-1]]
            j.channels = names
            j.channel_start = n_channels
            n_channels += count
            i += 2 + count
        elif tok == "MOTION":
            motion_line = n
            break
        else:
            raise err(n, f"unexpected {tok[:40]!r} in the HIERARCHY")
    if motion_line is None:
        where = f"{len(stack)} joint(s) still open" if stack else "no MOTION section"
        raise err(tokens[-1][1], f"the hierarchy is cut off: file ends with {where}")
    if stack or pending is not None:
        raise err(motion_line, f"the hierarchy is cut off: MOTION with {len(stack)} joint(s) still open")
    if not joints:
        raise err(motion_line, "no ROOT before MOTION")
    if n_channels == 0:
        raise err(motion_line, "the hierarchy declares no channels")
    if len(tokens[i][0]) != len(lines[motion_line - 1].strip()):
        raise err(motion_line, "MOTION must stand alone on its line")

    rows = [(n, line) for n, line in enumerate(lines[motion_line:], motion_line + 1) if line.strip()]
    frames = frame_time = None
    for key in ("frames", "frame time"):
        if not rows:
            raise err(motion_line, f"the MOTION section lacks its '{key.title()}:' line")
        n, line = rows.pop(0)
        k, sep, value = line.partition(":")
        if not sep or k.strip().lower() != key:
            raise err(n, f"expected '{key.title()}:', found {line.strip()[:40]!r}")
        try:
            v = int(value) if key == "frames" else float(value)
        except ValueError:
            raise err(n, f"{key.title()}: {value.strip()[:40]!r} is not a number") from None
        if key == "frames":
            if v < 0:
                raise err(n, f"Frames: {v} is negative")
            frames = v
        else:
            if not (np.isfinite(v) and v > 0):
                raise err(n, f"Frame Time: {value.strip()} is not a positive duration")
            frame_time = v
    if len(rows) > frames:
        raise err(rows[frames][0], f"{len(rows)} motion rows but 'Frames: {frames}'")
    warnings_: List[str] = []
    counts = [len(line.split()) for _, line in rows]
    if rows and counts[-1] != n_channels and len(rows) < frames:
        warnings_.append(f"{source}:{rows[-1][0]}: the last motion row is cut off "
                         f"({counts[-1]} of {n_channels} values): dropped")
        rows, counts = rows[:-1], counts[:-1]
    for (n, _), c in zip(rows, counts):
        if c != n_channels:
            raise err(n, f"motion row has {c} values, the hierarchy declares {n_channels} channels")
    values = [t for _, line in rows for t in line.split()]
    try:
        motion = np.array(values, dtype=np.float64).reshape(len(rows), n_channels)
    except ValueError:
        for n, line in rows:
            for t in line.split():
                try:
                    float(t)
                except ValueError:
                    raise err(n, f"motion value {t[:40]!r} is not a number") from None
        raise
    bad = ~np.isfinite(motion)
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise err(rows[r][0], f"motion value {motion[r, c]} (channel {c + 1}) is not finite")
    if len(rows) < frames:
        warnings_.append(f"{source}: the motion ends after {len(rows)} of {frames} frames "
                         f"(file cut off?); {len(rows)} frames kept")
    if len(rows) == 0:
        raise err(motion_line, f"no complete motion row (Frames: {frames})")
    return BvhClip(joints=joints, frame_time=frame_time, motion=motion, warnings=warnings_)


def load_bvh(path: str) -> BvhClip:
    """Reads and parses a BVH file; ``BvhFormatError`` for anything but a well-formed text BVH."""
    with open(path, "rb") as f:
        data = f.read()
    nul = data.find(b"\0")
    try:
        if nul >= 0:
            raise UnicodeDecodeError("utf-8", data, nul, nul + 1, "NUL byte")
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise BvhFormatError(path, line, f"binary data (byte 0x{data[e.start]:02X} at offset {e.start}): "
                                         "not a BVH text file") from None
    return parse_bvh_text(text, path)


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
