"""Writes Tests/Golden/metrics.txt: two short synthetic sequences (prediction, ground truth, masks) and what the
Python ``metrics.MetricAccumulator`` makes of them, the prediction's figures and the ground truth's own
(``ground_truth_result``), for the C# ``MetricAccumulator`` test.

Keys: ``sequences`` (frame counts), ``pred`` and ``gt`` (frames x 22 x 3, m, float32-exact), ``masks``
(frames x 2, 1 = tracked), ``nan_frame`` (a prediction frame both sides set to NaN: skipped, and the derivative
chain restarts), then ``pred_<metric>`` and ``gt_<metric>`` for MPJPE, UPE, LPE, HPE, RPE, MPJVE, Jitter, Skate,
Ground, Penetration, Floating, HPE_masked.

    python3 -m egomdm_train.golden_metrics [--out DIR]
"""
from __future__ import annotations


import numpy as np

from . import metrics as M
from .golden_format import GOLDEN_DIR, write_golden, run_writer

NAME = "metrics.txt"
SEQUENCES = (40, 25)
NAN_FRAME = 17
KEYS = ("MPJPE", "UPE", "LPE", "HPE", "RPE", "MPJVE", "Jitter", "Skate", "Ground", "Penetration", "Floating",
        "HPE_masked")


def _f32(a):
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def data(seed: int = 5):
    rng = np.random.default_rng(seed)
    n = sum(SEQUENCES)
    t = np.arange(n) / 60.0
    base = rng.uniform(-0.3, 0.3, size=(22, 3)) + np.array([0.0, 0.9, 0.0])
    base[[7, 8, 10, 11], 1] = 0.05
    walk = np.stack([0.8 * t, 0.02 * np.sin(2 * np.pi * 2 * t), 0.1 * np.sin(2 * np.pi * 0.5 * t)], 1)
    gt = base[None] + walk[:, None]
    gt[:, [7, 10], 0] -= 0.5 * walk[:, None, 0]  # the left foot slower: in contact on some frames
    pred = gt + 0.02 * rng.normal(size=gt.shape) + 0.01
    pred[:, 0, 1] -= 0.96  # some frames below the floor
    masks = np.ones((n, 2))
    masks[10:22, 0] = 0
    masks[30:50, 1] = 0
    return _f32(pred), _f32(gt), masks


def results(pred, gt, masks):
    p = pred.copy()
    p[NAN_FRAME] = np.nan
    acc = M.MetricAccumulator()
    s = 0
    for n in SEQUENCES:
        acc.add(p[s:s + n], gt[s:s + n], masks[s:s + n])
        s += n
    return acc.result(), acc.ground_truth_result()


def write(out_dir: str = GOLDEN_DIR) -> str:
    pred, gt, masks = data()
    r, g = results(pred, gt, masks)
    entries = {"sequences": np.array(SEQUENCES, dtype=np.int64), "nan_frame": NAN_FRAME, "pred": pred, "gt": gt,
               "masks": masks.astype(np.int64)}
    for k in KEYS:
        entries["pred_" + k] = float(r[k])
        entries["gt_" + k] = float(g[k]) if np.isfinite(g[k]) else 0.0
    return write_golden(NAME, entries, header="Metrics golden vectors (egomdm_train.golden_metrics); regenerate, do not edit.",
                        directory=out_dir)


def main(argv=None):
    run_writer("egomdm_train.golden_metrics", __doc__, write, argv)


if __name__ == "__main__":
    main()
