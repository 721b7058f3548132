"""Writes Tests/Golden/filter.txt: what the Python output filter (``smoothing.py``, model.md decoding step 0b)
makes of a few signals, for the C# ``OneEuroFilter`` and ``SampleFilter`` tests.

Keys: ``frames`` (n), ``dt``; ``signals`` (n x 4 channels: a step, a ramp, a sine with noise, a fast sine with a
NaN at frame ``nan_frame`` that restarts that channel, written as 0 and not compared); per parameter set i in
``params`` (rows of min cutoff, beta, derivative cutoff): ``filtered_<i>`` (n x 4). The sample part:
``sample_frames`` (m), ``origin`` (m x 3), ``yaw`` (m), ``x0`` (m x 125), and ``sample_filtered`` (m x 125:
``filter_samples`` with ``sample_params``). Inputs are float32-exact.

    python3 -m egomdm_train.golden_filter [--out DIR]
"""
from __future__ import annotations


import numpy as np

from . import smoothing as F
from .golden_format import GOLDEN_DIR, write_golden, run_writer

NAME = "filter.txt"
FRAMES = 90
NAN_FRAME = 40
PARAMS = ((1.0, 0.0, 1.0), (1.0, 1.0, 1.0), (0.5, 5.0, 2.0), (3.0, 0.3, 1.0))
SAMPLE_FRAMES = 30
SAMPLE_PARAMS = (1.5, 0.8, 1.0)


def _f32(a):
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def signals(seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = np.arange(FRAMES) / 60.0
    step = np.where(np.arange(FRAMES) >= 10, 1.0, 0.0)
    ramp = 0.8 * t - 0.2
    noisy = 0.3 * np.sin(2 * np.pi * 0.7 * t) + 0.01 * rng.normal(size=FRAMES)
    fast = 0.5 * np.sin(2 * np.pi * 4.0 * t)
    out = _f32(np.stack([step, ramp, noisy, fast], axis=1))
    out[NAN_FRAME, 3] = np.nan
    return out


def sample_session(seed: int = 11):
    rng = np.random.default_rng(seed)
    m = SAMPLE_FRAMES
    t = np.arange(m) / 60.0
    x = 0.3 * rng.normal(size=(m, 125)) + 0.05 * np.sin(2 * np.pi * 1.3 * t)[:, None]
    origin = np.stack([0.9 * t, np.zeros(m), 0.3 * t], axis=1)
    yaw = 0.4 + 1.5 * t
    return _f32(x), _f32(origin), _f32(yaw)


def write(out_dir: str = GOLDEN_DIR) -> str:
    sig = signals()
    entries = {"frames": FRAMES, "dt": F.TICK_SECONDS, "nan_frame": NAN_FRAME,
               "signals": np.nan_to_num(sig, nan=0.0), "params": np.array(PARAMS)}
    for i, (mc, b, dc) in enumerate(PARAMS):
        entries[f"filtered_{i}"] = np.nan_to_num(F.one_euro(sig, F.TICK_SECONDS, mc, b, dc).astype(np.float64), nan=0.0)
    x, origin, yaw = sample_session()
    entries.update({"sample_frames": SAMPLE_FRAMES, "origin": origin, "yaw": yaw, "x0": x,
                    "sample_params": np.array(SAMPLE_PARAMS)})
    entries["sample_filtered"] = F.filter_samples(x, origin, yaw, F.OutputFilter(True, *SAMPLE_PARAMS))
    return write_golden(NAME, entries, header="Output filter golden vectors (egomdm_train.golden_filter); "
                                              "regenerate, do not edit.", directory=out_dir)


def main(argv=None):
    run_writer("egomdm_train.golden_filter", __doc__, write, argv)


if __name__ == "__main__":
    main()
