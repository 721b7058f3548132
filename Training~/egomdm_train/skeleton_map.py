"""Joint maps from a BVH skeleton to the 22 body joints, loaded from ``Training~/skeletons/<name>.json``.

A map entry is either a BVH joint name, ``{"lerp": [a, b, t], "rotation_of": c}`` (position between two
joints, rotation of a third) or ``{"end_site": joint}`` (the joint's End Site, rotated with the joint), so a
new skeleton needs a JSON file and no code.
"""
from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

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
    reference_pose: Optional[Dict[str, Dict[str, float]]]  # the reference frame's rotation channels, by joint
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
    path = skeleton_path(name_or_path)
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
        reference_clip=ref["clip"], reference_frame=int(ref["frame"]),
        reference_pose={j: {c: float(v) for c, v in chans.items()} for j, chans in d["reference_pose"].items()}
        if "reference_pose" in d else None,
        skip_frames=int(d.get("skip_frames", 0)),
        entries=[joints[n] for n in JOINT_NAMES],
    )


def skeleton_path(name_or_path: str) -> str:
    return name_or_path if name_or_path.endswith(".json") else os.path.join(SKELETON_DIR, name_or_path + ".json")


def with_reference_pose(text: str, pose: Dict[str, Dict[str, float]]) -> str:
    """The skeleton map's JSON text with ``reference_pose`` (its last key) set to ``pose``; the rest of the text,
    hand-formatted, is kept as it is. Values are written by repr, so they read back to the same doubles."""
    d = json.loads(text)
    key = '"reference_pose"'
    body = text[:text.index(key)].rstrip().rstrip(",") if "reference_pose" in d else text.rstrip()[:-1].rstrip()
    lines = [f'    {json.dumps(j)}: {{' + ", ".join(f"{json.dumps(c)}: {v!r}" for c, v in chans.items()) + "}"
             for j, chans in pose.items()]
    out = body + ',\n  "reference_pose": {\n' + ",\n".join(lines) + "\n  }\n}\n"
    assert json.loads(out)["reference_pose"] == pose and {k: v for k, v in json.loads(out).items() if k != "reference_pose"} \
        == {k: v for k, v in d.items() if k != "reference_pose"}
    return out


def main(argv=None) -> int:
    import argparse
    import sys
    from . import dataset
    from .atomic import write_text_atomic
    from .bvh import BvhFormatError, load_bvh
    from .retarget import reference_pose_of_clip
    ap = argparse.ArgumentParser(prog="egomdm_train.skeleton_map",
                                 description="Writes a skeleton map's reference_pose from its reference clip.")
    ap.add_argument("--write-reference", metavar="NAME", required=True, help="skeleton map name (bandai, cmu) or .json path")
    ap.add_argument("--data-root", default=dataset.DEFAULT_DATA_ROOT)
    a = ap.parse_args(argv)
    path = skeleton_path(a.write_reference)
    skel = load_skeleton_map(path)
    clip_path = os.path.join(a.data_root, dataset.DATASET_ROOTS.get(skel.name, skel.name), skel.reference_clip)
    if not os.path.isfile(clip_path):
        print(f"error: reference clip {clip_path} not found (unpack the mocap: bash Tools~/unpack_mocap.sh)", file=sys.stderr)
        return 2
    try:
        pose = reference_pose_of_clip(load_bvh(clip_path), skel.reference_frame)
    except BvhFormatError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    with open(path, encoding="utf-8") as f:
        text = f.read()
    write_text_atomic(path, with_reference_pose(text, pose))
    print(f"{path}: reference_pose of {len(pose)} joints from {clip_path} frame {skel.reference_frame}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
