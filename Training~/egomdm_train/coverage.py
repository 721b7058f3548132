"""How far a split's motion lies from the training data: the nearest training pose to each frame, found
knowing the truth.

    python3 -m egomdm_train.coverage --data Training~/cache/dataset-v2.npz --split heldout \
        [--pool-stride 1] [--query-stride 8] [--json out.json]

Each frame becomes a descriptor: its 22 joints relative to the head joint, in the body's own heading frame
(the shoulder line's), divided by the body's height. That is the pose a model has to produce once the head is
known (the decoder anchors the head to the HMD), with where the user faces and the body's size taken out,
since the training clips come on bodies of every height. For every query frame the nearest training
descriptor is looked up twice: over the whole body, and over the 8 leg joints alone (a leg pose taken from
any training frame, whatever the upper body did there). The errors of those nearest poses, scaled back to the
query's body, are an oracle's: no model sees the truth, so a model that only reproduces training postures
cannot beat them, and a target below them asks for postures that nothing in the training data shows. They
are not a bound on every model (a network can blend and extrapolate between poses), but they measure the
data's coverage, which is what limits this kind of error.
"""
from __future__ import annotations

import argparse
import json
import os
from typing import Dict, Optional, Sequence

import numpy as np
import torch

from . import body as B
from . import canonical as C
from . import rotations as R
from .evaluate import SPLITS

HEAD = B.JOINT_INDEX["head"]
L_SHOULDER, R_SHOULDER = B.JOINT_INDEX["L_shoulder"], B.JOINT_INDEX["R_shoulder"]


def pose_descriptor(joints: np.ndarray, height: float) -> np.ndarray:
    """[n, 22, 3] float32: ``joints`` [n, 22, 3] relative to the head joint, turned into the body's own heading
    frame (the shoulder line's, so two frames of one pose match however the head is turned) and divided by
    ``height`` (metres)."""
    j = np.asarray(joints, dtype=np.float64)
    right = j[:, R_SHOULDER] - j[:, L_SHOULDER]
    yaw_q = R.yaw(np.arctan2(-right[:, 2], right[:, 0]))   # the forward (-right.z, 0, right.x) as C.heading_yaw
    rel = C.point_to_canonical(j, j[:, HEAD:HEAD + 1], yaw_q[:, None, :])
    return (rel / float(height)).astype(np.float32)


class PoseIndex:
    """Pool descriptors [m, 22, 3] prepared once for nearest-row lookups over a subset of the joints."""

    def __init__(self, pool: np.ndarray, joints: Optional[Sequence[int]] = None):
        self.pool = np.ascontiguousarray(pool, dtype=np.float32)
        self.joints = list(range(self.pool.shape[1])) if joints is None else list(joints)
        # over every joint the rows are a view of the pool (2 M training frames are 550 MB), else a copy
        rows = self.pool if joints is None else self.pool[:, self.joints]
        self._rows = torch.from_numpy(np.ascontiguousarray(rows.reshape(len(self.pool), -1)))
        self._norms = (self._rows * self._rows).sum(1)

    def nearest(self, query: np.ndarray, chunk: Optional[int] = None) -> np.ndarray:
        """Index of the nearest pool row (Euclidean over the index's joints) to each descriptor [n, 22, 3].
        Queries go in chunks whose distance matrix stays near 256 M floats (1 GB) unless ``chunk`` says."""
        flat = np.ascontiguousarray(np.asarray(query, dtype=np.float32)[:, self.joints].reshape(len(query), -1))
        chunk = chunk or max(1, (1 << 28) // max(1, len(self._rows)))
        out = np.empty(len(flat), dtype=np.int64)
        for s in range(0, len(flat), chunk):
            q = torch.from_numpy(flat[s:s + chunk])
            # |q - p|^2 without |q|^2, which does not change the argmin
            out[s:s + chunk] = (self._norms[None] - 2.0 * q @ self._rows.T).argmin(1).numpy()
        return out

    def errors(self, query: np.ndarray) -> np.ndarray:
        """Per-frame, per-joint distance [n, 22] (descriptor units) from each query descriptor to its nearest
        pool descriptor, the nearest chosen over the index's joints only."""
        return np.linalg.norm(self.pool[self.nearest(query)] - query, axis=-1)


def clip_descriptors(data: Dict[str, np.ndarray], clip: int, stride: int) -> np.ndarray:
    s, n = int(data["clip_start"][clip]), int(data["clip_len"][clip])
    return pose_descriptor(np.asarray(data["joints"][s:s + n:stride]), float(data["clip_height"][clip]))


def coverage(data: Dict[str, np.ndarray], split: str = "heldout", pool_stride: int = 1,
             query_stride: int = 8) -> Dict[str, Dict[str, float]]:
    """Per style of ``split`` (and "all"): frames, the whole-body nearest pose's MPJPE and LPE and the legs-only
    nearest pose's LPE, in cm on the query's body. The pool is every ``pool_stride``-th frame of the training
    split (all body variants)."""
    split_of = np.asarray(data["clip_split"])
    train = np.nonzero(split_of == SPLITS["train"])[0]
    if len(train) == 0:
        raise ValueError("the cache holds no training clips to look poses up in")
    pool = np.concatenate([clip_descriptors(data, c, pool_stride) for c in train])
    whole_body, legs_only = PoseIndex(pool), PoseIndex(pool, B.LOWER)
    sums: Dict[str, np.ndarray] = {}
    for c in np.nonzero(split_of == SPLITS[split])[0]:
        q = clip_descriptors(data, int(c), query_stride)
        if len(q) == 0:
            continue
        cm = 100.0 * float(data["clip_height"][c])
        full = whole_body.errors(q) * cm
        legs = legs_only.errors(q)[:, list(B.LOWER)] * cm
        terms = np.array([len(q), full.mean(1).sum(), full[:, list(B.LOWER)].mean(1).sum(), legs.mean(1).sum()])
        for key in (str(data["clip_style"][c]), "all"):
            sums[key] = sums.get(key, 0.0) + terms
    return {k: {"frames": int(v[0]), "MPJPE": v[1] / v[0], "LPE": v[2] / v[0], "LPE_legs_only": v[3] / v[0]}
            for k, v in sums.items()}


def format_table(rows: Dict[str, Dict[str, float]]) -> str:
    lines = ["| style | frames | nearest pose MPJPE | nearest pose LPE | nearest legs LPE |", "|---|---|---|---|---|"]
    for k in sorted(rows, key=lambda s: (s == "all", s)):
        r = rows[k]
        lines.append(f"| {k} | {r['frames']:,} | {r['MPJPE']:.2f} | {r['LPE']:.2f} | {r['LPE_legs_only']:.2f} |")
    return "\n".join(lines)


def main(argv: Optional[Sequence[str]] = None) -> None:
    p = argparse.ArgumentParser(description="Nearest-training-pose errors of a split (Training~/README.md)")
    p.add_argument("--data", required=True, help="dataset cache (.npz)")
    p.add_argument("--split", default="heldout", choices=sorted(SPLITS))
    p.add_argument("--pool-stride", type=int, default=1, help="every N-th training frame forms the pool")
    p.add_argument("--query-stride", type=int, default=8, help="every N-th frame of the split is looked up")
    p.add_argument("--json", default=None, help="also write the figures to this file")
    a = p.parse_args(argv)
    from .atomic import SameFileError, atomic_open, refuse_input_as_output
    if a.json:
        try:
            refuse_input_as_output(a.json, [a.data], "--json")
        except SameFileError as e:
            p.error(str(e))
    if a.pool_stride < 1 or a.query_stride < 1:
        p.error("strides must be at least 1")
    if not os.path.isfile(a.data):
        p.error(f"dataset cache {a.data} not found: build it with "
                "`python3 -m egomdm_train.dataset build --out Training~/cache/dataset-v2.npz`")
    torch.set_num_threads(1)
    keys = ("joints", "clip_start", "clip_len", "clip_split", "clip_style", "clip_height")
    with np.load(a.data) as z:
        missing = [k for k in keys if k not in z.files]
        if missing:
            p.error(f"{a.data} is not a dataset cache: it lacks {', '.join(missing)}")
        data = {k: z[k] for k in keys}
    try:
        rows = coverage(data, a.split, a.pool_stride, a.query_stride)
    except ValueError as e:
        p.error(f"{a.data}: {e}")
    print(format_table(rows))
    if a.json:
        with atomic_open(a.json, "w", inputs=[a.data], encoding="utf-8") as f:
            json.dump({"split": a.split, "pool_stride": a.pool_stride, "query_stride": a.query_stride, "styles": rows},
                      f, indent=2)


if __name__ == "__main__":
    main()
