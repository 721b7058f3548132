"""Writes Tests/Golden/footplant.txt: a session of samples and frames, and what the Python foot plant
(``sample.plant_feet``, model.md decoding step 0) makes of them, for the C# ``FootPlanter`` test.

Keys: ``frames`` (n), ``origin`` (n x 3 canonical origins), ``yaw`` (n), ``x0`` (n x 125 de-normalised
samples), ``nan_entries`` (frame, entry pairs that both sides set to NaN before planting: the file holds only
finite numbers), and per weight w in ``weights``: ``planted_<i>`` (n x 6: left then right ankle relative
positions after the plant with ``weights[i]``; a NaN input stays NaN, written as 0 and not compared). The session walks and turns with alternating contacts, and has frames
that exercise every rule: contact probabilities outside [0, 1], a 0.5 m jump (the ankles are released), a
non-finite ankle (forgotten for one frame) and a non-finite contact (no pull). Inputs are rounded to float32
before planting, so the C# side sees exactly the numbers the expected outputs came from.

    python3 -m egomdm_train.golden_plant [--out DIR]
"""
from __future__ import annotations


import numpy as np

from . import sample as S
from .golden_format import GOLDEN_DIR, write_golden, run_writer

NAME = "footplant.txt"
WEIGHTS = (0.5, 1.0, 0.0)
FRAMES = 48
JUMP_FRAME = 30
NAN_ANKLE_FRAME = 20
NAN_CONTACT_FRAME = 25


def _f32(a):
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def session(seed: int = 7):
    """(x0 [n,125], origin [n,3], yaw [n]) of a short synthetic walk, float32-exact."""
    rng = np.random.default_rng(seed)
    n = FRAMES
    t = np.arange(n) / 60.0
    x = rng.normal(scale=0.2, size=(n, S.X_DIM))
    origin = np.stack([0.9 * t, np.zeros(n), 0.3 * t], axis=1)
    origin[JUMP_FRAME:] += (0.5, 0.0, 0.0)
    yaw = 0.4 + 1.2 * t
    phase = 2.0 * np.pi * 1.5 * t
    # Contacts: mostly near 0 or 1, alternating between the feet, a few outside [0, 1] (the plant clamps them).
    x[:, 0] = 0.5 + 0.6 * np.sin(phase)
    x[:, 1] = 0.5 - 0.6 * np.sin(phase)
    x[:, 4:7] = (0.01, 0.93, 0.02) + 0.01 * rng.normal(size=(n, 3))
    for k, j in enumerate((7, 8)):
        s = S._REL_START[j]
        side = -1.0 if k == 0 else 1.0
        x[:, s] = 0.1 * side + 0.02 * rng.normal(size=n)
        x[:, s + 1] = -0.85 + 0.01 * rng.normal(size=n)
        x[:, s + 2] = 0.15 * np.sin(phase + k * np.pi) + 0.01 * rng.normal(size=n)
    return _f32(x), _f32(origin), _f32(yaw)


def nan_entries() -> np.ndarray:
    """[(frame, entry)]: the left ankle's z at one frame, the right contact at another."""
    return np.array([[NAN_ANKLE_FRAME, S._REL_START[7] + 2], [NAN_CONTACT_FRAME, 1]], dtype=np.int64)


def with_nans(x) -> np.ndarray:
    out = np.array(x, copy=True)
    for f, e in nan_entries():
        out[f, e] = np.nan
    return out


def ankles(x) -> np.ndarray:
    """[n,6] the two ankles' relative positions, left then right."""
    return np.concatenate([x[:, S._REL_START[j]:S._REL_START[j] + 3] for j in (7, 8)], axis=1)


def write(out_dir: str = GOLDEN_DIR) -> str:
    x, origin, yaw = session()
    entries = {"frames": FRAMES, "weights": np.array(WEIGHTS), "origin": origin, "yaw": yaw, "x0": x,
               "nan_entries": nan_entries()}
    for i, w in enumerate(WEIGHTS):
        planted = ankles(S.plant_feet(with_nans(x), origin, yaw, w))
        entries[f"planted_{i}"] = np.nan_to_num(planted, nan=0.0)
    return write_golden(NAME, entries, header="Foot plant golden vectors (egomdm_train.golden_plant); regenerate, do not edit.",
                        directory=out_dir)


def main(argv=None):
    run_writer("egomdm_train.golden_plant", __doc__, write, argv)


if __name__ == "__main__":
    main()
