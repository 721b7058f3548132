"""Golden vectors for the C# Random, Masking and Signals tests: ``rng.txt``, ``masking.txt``, ``signals.txt``.

    python3 -m egomdm_train.golden_signals [out_dir]
"""
from __future__ import annotations

import sys

import numpy as np

from . import body
from . import rotations as R
from .golden_format import GOLDEN_DIR, write_golden
from .masking import mask_window
from .rng import Pcg32
from .signals import compute_cond

RNG_SEEDS = (0, 1, 42, 123456789)
MASK_SEEDS = tuple(range(20))
MASK_LENGTHS = (120, 37)
SIGNAL_FRAMES = 20
RIGHT_UNTRACKED = range(7, 11)  # a masked stretch in the middle of the recording
PITCH_PAST_VERTICAL_FRAME = 13


def synthetic_recording(n: int = SIGNAL_FRAMES):
    """Devices [n,3,7] and tracked [n,3] of a made-up 60 Hz recording: the head turns (yaw up to ~2 rad),
    walks and looks up until, on one frame, it pitches past 90 degrees; controllers swing and twist; the right one is untracked
    for a few frames."""
    t = np.arange(n) / 60.0
    dev = np.zeros((n, 3, 7))
    yaw = 0.15 * np.arange(n) - 0.02 * np.arange(n) ** 1.5
    # a smooth nod up that peaks past vertical (100 degrees: looking up and backwards) at one frame
    pitch = np.radians(100.0) * np.sin(0.5 * np.pi * np.arange(n) / PITCH_PAST_VERTICAL_FRAME)
    roll = 0.1 * np.cos(5.0 * t)
    q_head = R.mul(R.yaw(yaw), R.mul(R.from_axis_angle([1.0, 0.0, 0.0], -pitch), R.from_axis_angle([0.0, 0.0, 1.0], roll)))
    head = np.stack([0.3 + 0.8 * t, 1.62 + 0.02 * np.sin(11.0 * t), -0.4 + 0.5 * t], axis=-1)
    dev[:, 0, :3] = head
    dev[:, 0, 3:] = q_head
    for k, side in ((1, -1.0), (2, 1.0)):
        local = np.stack([side * (0.25 + 0.05 * np.sin(6.0 * t + k)), -0.45 + 0.1 * np.cos(4.0 * t),
                          0.2 + 0.15 * np.sin(5.0 * t * k)], axis=-1)
        dev[:, k, :3] = head + R.rotate(R.yaw(yaw), local)
        spin = R.from_axis_angle(np.array([0.3 * k, 1.0, -0.5]), 1.5 * np.sin(3.0 * t + k) + 0.4 * k)
        dev[:, k, 3:] = R.mul(R.yaw(yaw), spin)
    tracked = np.ones((n, 3), dtype=bool)
    tracked[list(RIGHT_UNTRACKED), 2] = False
    return dev, tracked


def write(out_dir: str = GOLDEN_DIR) -> list:
    paths = []
    rng_entries = {}
    for s in RNG_SEEDS:
        r = Pcg32(s)
        rng_entries[f"seed_{s}"] = np.array([r.next_uint() for _ in range(16)], dtype=np.int64)
    for s in RNG_SEEDS:
        r = Pcg32(s)
        rng_entries[f"gauss_{s}"] = [r.next_gaussian() for _ in range(8)]
    paths.append(write_golden("rng.txt", rng_entries, directory=out_dir, header=(
        "Pcg32 (Documentation~/signals.md). seed_<s>: first 16 NextUInt() of a fresh Pcg32(s);\n"
        "gauss_<s>: first 8 NextGaussian() of a fresh Pcg32(s). Written by egomdm_train.golden_signals.")))

    mask_entries = {}
    for n in MASK_LENGTHS:
        for s in MASK_SEEDS:
            left, right = mask_window(Pcg32(s), n)
            mask_entries[f"seed_{s}_n_{n}"] = np.concatenate([left, right]).astype(np.int64)
    paths.append(write_golden("masking.txt", mask_entries, directory=out_dir, header=(
        "Synthetic masking windows (signals.md): left mask then right mask, 1 = tracked, for one window of n\n"
        "frames drawn from a fresh Pcg32(s). Written by egomdm_train.golden_signals.")))

    dev, tracked = synthetic_recording()
    feats = body.body_features(body.default_offsets())
    cond = compute_cond(dev, feats, tracked, dtype=np.float64)
    sig = {"body": feats}
    for i in range(dev.shape[0]):
        sig[f"frame_{i}_devices"] = np.concatenate(
            [np.concatenate([dev[i, k], [1.0 if tracked[i, k] else 0.0]]) for k in range(3)])
    for i in range(dev.shape[0]):
        sig[f"frame_{i}_cond"] = cond[i]
    paths.append(write_golden("signals.txt", sig, directory=out_dir, header=(
        "Condition vectors (signals.md) of a synthetic 20-frame, 60 Hz recording, frame 0 being the first\n"
        "(velocities 0). frame_<i>_devices: head, left, right x (pos xyz, quat xyzw, tracked 0/1), already at\n"
        "tick times; frame_<i>_cond: 69 floats (double precision); body: the 22 body\n"
        "floats. Frame 13 pitches the head past 90 degrees; the right controller is untracked on frames 7-10.\n"
        "Written by egomdm_train.golden_signals.")))
    return paths


if __name__ == "__main__":
    for p in write(sys.argv[1] if len(sys.argv) > 1 else GOLDEN_DIR):
        print(p)
