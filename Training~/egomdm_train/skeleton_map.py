"""Joint maps from a BVH skeleton to the 22 body joints, loaded from ``Training~/skeletons/<name>.json``.

A map entry is either a BVH joint name, ``{"lerp": [a, b, t], "rotation_of": c}`` (position between two
joints, rotation of a third) or ``{"end_site": joint}`` (the joint's End Site, rotated with the joint), so a
new skeleton needs a JSON file and no code.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Dict, List, Tuple

import numpy as np

from .body import JOINT_NAMES, NUM_JOINTS
from .bvh import BvhClip

SKELETON_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "skeletons"))


@dataclass
class SkeletonMap:
    name: str
    dataset: str
    licence: str
    unit_scale: float
    fps_override: Dict[str, float]
    reference_clip: str  # relative to the dataset root
    reference_frame: int
    skip_frames: int  # leading frames that are not motion (cgspeed files open with a T-pose frame)
    entries: List[object]  # one per body joint, as in the JSON

    def resolve(self, clip: BvhClip) -> List[Tuple[Tuple[int, int, float], int]]:
        """Per body joint: ((node a, node b, t), rotation node) on ``clip``'s node list; position is
        lerp(P_a, P_b, t)."""
        out = []
        for entry in self.entries:
            if isinstance(entry, str):
                k = clip.index(entry)
                out.append(((k, k, 0.0), k))
            elif "lerp" in entry:
                a, b, t = entry["lerp"]
                out.append(((clip.index(a), clip.index(b), float(t)), clip.index(entry.get("rotation_of", a))))
            elif "end_site" in entry:
                j = clip.index(entry["end_site"])
                e = clip.index(entry["end_site"] + "_end")
                out.append(((e, e, 0.0), j))
            else:
                raise ValueError(f"skeleton {self.name}: unknown joint rule {entry!r}")
        return out

    def mapped(self, clip: BvhClip, node_rot: np.ndarray, node_pos: np.ndarray):
        """(rotations [F,22,3,3], positions [F,22,3]) of the body joints, still in BVH space and units."""
        res = self.resolve(clip)
        f = node_pos.shape[0]
        pos = np.empty((f, NUM_JOINTS, 3))
        rot = np.empty((f, NUM_JOINTS, 3, 3))
        for j, ((a, b, t), r) in enumerate(res):
            pos[:, j] = (1.0 - t) * node_pos[:, a] + t * node_pos[:, b]
            rot[:, j] = node_rot[:, r]
        return rot, pos

    def source_fps(self, clip: BvhClip, path: str) -> float:
        """The clip's frame rate: an override for its folder (a header known to be wrong) or the header."""
        folder = os.path.basename(os.path.dirname(os.path.abspath(path)))
        return float(self.fps_override.get(folder, clip.fps))


def load_skeleton_map(name_or_path: str) -> SkeletonMap:
    path = name_or_path if name_or_path.endswith(".json") else os.path.join(SKELETON_DIR, name_or_path + ".json")
    with open(path, encoding="utf-8") as f:
        d = json.load(f)
    joints = d["joints"]
    missing = [n for n in JOINT_NAMES if n not in joints]
    if missing:
        raise ValueError(f"skeleton map {path} lacks {missing}")
    ref = d["reference"]
    return SkeletonMap(
        name=d["name"], dataset=d.get("dataset", d["name"]), licence=d.get("licence", ""),
        unit_scale=float(d["unit_scale"]), fps_override={k: float(v) for k, v in d.get("fps_override", {}).items()},
        reference_clip=ref["clip"], reference_frame=int(ref["frame"]), skip_frames=int(d.get("skip_frames", 0)),
        entries=[joints[n] for n in JOINT_NAMES],
    )
