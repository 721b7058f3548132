"""Evaluation metrics of the seed (section 3) in the seed's units, on joint positions [n,22,3] in metres at
60 fps. Every metric is a mean over (joint, frame) terms; ``MetricAccumulator`` sums the terms over clips
so a data set's figure weights every term equally (no per-clip averaging).

Definitions (``p`` prediction, ``g`` ground truth, ``dt = 1/60``):
- PE of a joint group (MPJPE all 22, UPE upper 14, LPE lower 8, HPE hands, RPE root): mean over group joints
  and frames of ``|p - g|``, cm. No alignment.
- MPJVE: mean over joints and frames t >= 1 of ``|(p_t - p_{t-1}) - (g_t - g_{t-1})| / dt``, cm/s.
- Jitter: mean over joints and frames t >= 3 of ``|p_t - 3 p_{t-1} + 3 p_{t-2} - p_{t-3}| / dt^3``, in
  10^2 m/s^3 (the m/s^3 value divided by 100).
- Skate: over the (joint, frame t >= 1) pairs of ankles and feet (7, 8, 10, 11) where the ground-truth joint
  moved less than 1 cm since t-1, the mean horizontal (XZ) displacement of the predicted joint, cm.
- Ground: per frame ``h = min_j p_y`` (the floor is y = 0). Penetration = mean over frames of ``max(-h, 0)``,
  floating = mean over frames of ``max(h, 0)``; Ground = (penetration + floating) / 2, cm.
- Diversity: for S samples of the same input, mean over pairs i < j of the mean over lower-body joints and
  frames of ``|p_i - p_j|``, cm.
- HPE-masked: mean over (hand, frame) pairs where that hand's controller position is masked of ``|p - g|``
  of the hand joint (20 left, 21 right), cm; NaN when nothing was masked.

``MetricAccumulator.per_joint`` also gives the PE and the Jitter of each joint alone (a diagnostic: where a
model's error or roughness sits); their means over the 22 joints are MPJPE and Jitter.
"""
from __future__ import annotations

from typing import Dict, Optional

import numpy as np

from . import body as B
from . import rotations as R

FPS = 60.0
CONTACT_THRESHOLD_M = 0.01
FOOT_JOINTS = (7, 8, 10, 11)
CM = 100.0

GROUPS = {"MPJPE": tuple(range(22)), "UPE": B.UPPER, "LPE": B.LOWER, "HPE": B.HANDS, "RPE": B.ROOT}
ORDER = ("MPJPE", "UPE", "LPE", "HPE", "RPE", "MPJVE", "Jitter", "Skate", "Ground", "Penetration", "Floating",
         "HPE_masked", "Diversity")


def position_error_terms(pred, gt, joints):
    """(cm sum, count) of ``|p - g|`` over ``joints`` and frames: the terms of a PE metric."""
    d = np.linalg.norm(pred[:, joints] - gt[:, joints], axis=-1)
    return d.sum() * CM, d.size


def _mpjve_terms(pred, gt):
    if len(pred) < 2:
        return 0.0, 0
    d = np.linalg.norm(np.diff(pred, axis=0) - np.diff(gt, axis=0), axis=-1) * FPS
    return d.sum() * CM, d.size


def _jitter_per_term(pred):
    """[n-3, joints] third-difference magnitudes in 10^2 m/s^3 (empty for fewer than 4 frames)."""
    if len(pred) < 4:
        return np.zeros((0,) + pred.shape[1:-1])
    j3 = pred[3:] - 3.0 * pred[2:-1] + 3.0 * pred[1:-2] - pred[:-3]
    return np.linalg.norm(j3, axis=-1) * FPS ** 3 / 100.0


def _skate_terms(pred, gt):
    if len(pred) < 2:
        return 0.0, 0
    g = gt[:, FOOT_JOINTS]
    p = pred[:, FOOT_JOINTS]
    contact = np.linalg.norm(g[1:] - g[:-1], axis=-1) < CONTACT_THRESHOLD_M
    step = p[1:] - p[:-1]
    horiz = np.hypot(step[..., 0], step[..., 2])
    return horiz[contact].sum() * CM, int(contact.sum())


def _ground_terms(pred):
    h = pred[..., 1].min(axis=-1)
    return np.maximum(-h, 0.0).sum() * CM, np.maximum(h, 0.0).sum() * CM, h.size


def _masked_hand_terms(pred, gt, masks):
    if masks is None:
        return 0.0, 0
    masks = np.asarray(masks).reshape(len(pred), 2)
    s, c = 0.0, 0
    for side, joint in ((0, 20), (1, 21)):
        sel = masks[:, side] < 0.5
        if sel.any():
            d = np.linalg.norm(pred[sel, joint] - gt[sel, joint], axis=-1)
            s += d.sum() * CM
            c += d.size
    return s, c


def clip_offset_free_terms(pred, gt, heading, joints=tuple(range(22))):
    """Position-error terms (cm sum, count) after removing the clip's mean error per joint in the heading frame
    (``heading`` [n,4]: each frame's yaw rotation, ``canonical.frame_from_hmd``). A diagnostic, not a seed
    metric: what a per-user constant correction (a posture or stance the devices do not show) could at most
    recover is the gap between this and the plain PE."""
    pred = np.asarray(pred, dtype=np.float64)[:, list(joints)]
    gt = np.asarray(gt, dtype=np.float64)[:, list(joints)]
    if len(pred) == 0:
        return 0.0, 0
    inv = R.conj(np.asarray(heading, dtype=np.float64))[:, None, :]
    e = R.rotate(inv, pred - gt)
    d = np.linalg.norm(e - e.mean(axis=0, keepdims=True), axis=-1)
    return d.sum() * CM, d.size


def diversity(samples) -> float:
    """samples [S, n, 22, 3] -> cm (0 for fewer than two samples)."""
    s = np.asarray(samples, dtype=np.float64)[:, :, B.LOWER]
    S = s.shape[0]
    if S < 2:
        return 0.0
    vals = [np.linalg.norm(s[i] - s[j], axis=-1).mean() for i in range(S) for j in range(i + 1, S)]
    return float(np.mean(vals) * CM)


class MetricAccumulator:
    """Sums metric terms over clips; ``add`` one clip at a time (derivatives never cross clip borders)."""

    def __init__(self, with_ground_truth: bool = True):
        # The ground truth scored against itself over the frames this one accepts (C# GroundTruthResult).
        self._gt = MetricAccumulator(with_ground_truth=False) if with_ground_truth else None
        self._sum: Dict[str, float] = {}
        self._cnt: Dict[str, int] = {}
        self._div = []
        self.skipped_frames = 0
        self._joint = {"PE": [np.zeros(B.NUM_JOINTS), 0], "Jitter": [np.zeros(B.NUM_JOINTS), 0]}  # sums, frames

    def _put(self, key, s, c):
        self._sum[key] = self._sum.get(key, 0.0) + float(s)
        self._cnt[key] = self._cnt.get(key, 0) + int(c)

    def add(self, pred, gt, masks: Optional[np.ndarray] = None):
        """One clip. A frame with a non-finite position is skipped and restarts the derivative chain (as the
        C# ``MetricAccumulator``); ``skipped_frames`` counts them."""
        pred = np.asarray(pred, dtype=np.float64)
        gt = np.asarray(gt, dtype=np.float64)
        ok = np.all(np.isfinite(pred), axis=(1, 2)) & np.all(np.isfinite(gt), axis=(1, 2))
        if not ok.all():
            self.skipped_frames += int((~ok).sum())
            edges = np.flatnonzero(np.diff(np.concatenate([[0], ok.astype(np.int8), [0]])))
            for s, e in zip(edges[0::2], edges[1::2]):
                self.add(pred[s:e], gt[s:e], None if masks is None else np.asarray(masks)[s:e])
            return
        if self._gt is not None:
            self._gt.add(gt, gt, masks)
        err = np.linalg.norm(pred - gt, axis=-1)  # [n, 22] m, once for every group and the per-joint PE
        for k, joints in GROUPS.items():
            d = err[:, list(joints)]
            self._put(k, d.sum() * CM, d.size)  # = position_error_terms(pred, gt, joints)
        self._put("MPJVE", *_mpjve_terms(pred, gt))
        jit = _jitter_per_term(pred)
        self._put("Jitter", jit.sum(), jit.size)
        for key, terms in (("PE", err * CM), ("Jitter", jit)):
            self._joint[key][0] += terms.sum(axis=0)
            self._joint[key][1] += len(terms)
        self._put("Skate", *_skate_terms(pred, gt))
        pen, flo, c = _ground_terms(pred)
        self._put("Penetration", pen, c)
        self._put("Floating", flo, c)
        self._put("HPE_masked", *_masked_hand_terms(pred, gt, masks))

    def add_diversity(self, samples):
        """One input's S samples [S, n, 22, 3]; the reported value is the mean over inputs."""
        self._div.append(diversity(samples))

    def per_joint(self) -> Dict[str, np.ndarray]:
        """{"PE": [22] cm, "Jitter": [22] 10^2 m/s^3}: each joint's mean over the frames added (NaN before any)."""
        return {k: s / n if n else np.full(B.NUM_JOINTS, np.nan) for k, (s, n) in self._joint.items()}

    def result(self) -> Dict[str, float]:
        out = {}
        for k in self._sum:
            out[k] = self._sum[k] / self._cnt[k] if self._cnt[k] else float("nan")
        if "Penetration" in out:
            out["Ground"] = 0.5 * (out["Penetration"] + out["Floating"])
        out["Diversity"] = float(np.mean(self._div)) if self._div else float("nan")
        return {k: out[k] for k in ORDER if k in out}


    def ground_truth_result(self) -> Dict[str, float]:
        """The ground truth's own metrics over the frames ``result`` covers: its Jitter, Skate and Ground are the
        motion's own (position and velocity errors 0 by construction), to read a prediction's against."""
        return self._gt.result() if self._gt is not None else {}


def compute(pred, gt, masks=None) -> Dict[str, float]:
    """All metrics of one clip (pred, gt [n,22,3] metres; masks [n,2] 1 = tracked)."""
    acc = MetricAccumulator()
    acc.add(pred, gt, masks)
    return acc.result()
