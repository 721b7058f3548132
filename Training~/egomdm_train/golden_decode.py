"""Writes Tests/Golden/decode.txt: decoder inputs and the Python decoder's outputs for the C# PoseDecoder test.

Keys: ``body_offsets`` (22 x 3 rest offsets), ``cases`` (count), and per case i: ``frame_<i>`` (canonical
origin x, y, z, yaw), ``ctrl_<i>`` (left then right controller: pos3, quat4 xyzw, tracked 0/1), ``x0_<i>``
(125 de-normalised sample floats), ``positions_<i>`` (22 x 3 world joints), ``local_<i>`` (22 quaternions
xyzw), decoded without a head anchor; ``hmd_<i>`` (HMD pos3, quat4) with ``anchored_positions_<i>`` and
``anchored_local_<i>``, decoded with the head anchored to that HMD (model.md step 2b). Default IK settings. Every input is rounded to float32 before decoding, so the C# side (floats) sees
exactly the numbers the expected outputs were computed from.

    python3 -m egomdm_train.golden_decode [--out DIR]
"""
from __future__ import annotations

import argparse

import numpy as np

from . import body as B
from . import rotations as R
from . import sample as S
from .golden_format import GOLDEN_DIR, write_golden
from .layout import X_DIM

NAME = "decode.txt"


def _f32(a):
    return np.asarray(a, dtype=np.float32).astype(np.float64)


def _body():
    o = B.default_offsets()
    o[1] = (-0.095, -0.07, 0.01)
    o[2] = (0.093, -0.072, 0.008)
    o[13] = (-0.075, 0.115, -0.01)
    o[14] = (0.072, 0.118, -0.012)
    # slightly asymmetric limbs so left/right mix-ups show
    o[18] *= 1.03
    o[20] *= 0.97
    o[4] *= 1.02
    return _f32(o)


def _pose(rng):
    q = R.from_rotvec(rng.normal(scale=0.3, size=(22, 3)))
    q[[10, 11]] = R.IDENTITY
    q[18] = R.mul(R.from_axis_angle([0, 1, 0], -1.1), R.from_axis_angle([1, 0, 0], 0.4))
    q[19] = R.mul(R.from_axis_angle([0, 1, 0], 0.8), R.from_axis_angle([1, 0, 0], -0.3))
    q[4] = R.from_axis_angle([1, 0, 0], -0.7)
    q[5] = R.from_axis_angle([1, 0, 0], -0.3)
    return q


def _gt_case(rng, o, root, yaw_heading):
    q = _pose(rng)
    q[0] = R.mul(R.yaw(yaw_heading), q[0])
    pos, glob = B.fk(o, root[None], q[None])
    pos, glob = pos[0], glob[0]
    hmd_rot = glob[15]
    dev = np.zeros((1, 3, 7))
    dev[0, 0, :3] = pos[15] + R.rotate(hmd_rot, [0, 0.08, 0.09])
    dev[0, 0, 3:] = hmd_rot
    for side, wrist in ((1, 20), (2, 21)):
        dev[0, side, 3:] = glob[wrist]
        dev[0, side, :3] = pos[wrist] + R.rotate(glob[wrist], [0.08 * (2 * side - 3), -0.03, 0.0])
    x = S.encode(q[None], root[None], o, dev, np.array([[1.0, 0.0, 0.7, 0.2]]))[0]
    return x, dev[0]


def cases():
    """[(name, x0 [125], origin [3], yaw, ctrl [2, 8], hmd [7])] with ctrl rows pos3, quat4, tracked."""
    rng = np.random.default_rng(20261213)
    o = _body()
    out = []

    def add(name, x, dev, tracked=(1.0, 1.0), yaw=None, hmd_shift=(0.0, 0.0, 0.0)):
        from .canonical import frame_from_hmd
        origin, y, _ = frame_from_hmd(dev[0, :3], dev[0, 3:])
        ctrl = np.zeros((2, 8))
        ctrl[:, :7] = dev[1:3]
        ctrl[:, 7] = tracked
        hmd = dev[0].copy()
        hmd[:3] += hmd_shift
        out.append((name, x, origin, float(y if yaw is None else yaw), ctrl, hmd))

    # 0: clean encoded pose, both controllers tracked
    x, dev = _gt_case(rng, o, np.array([0.3, 0.95, -1.2]), 0.4)
    add("clean", x, dev)
    # 1: left controller masked and its pose far off (must be ignored); network output noisy
    x, dev = _gt_case(rng, o, np.array([-0.5, 0.9, 0.7]), -2.5)
    dev = dev.copy()
    dev[1, :3] += (3.0, -1.0, 2.0)
    add("masked_left_noisy", x + rng.normal(scale=0.02, size=X_DIM), dev, tracked=(0.0, 1.0))
    # 2: right wrist target far out of reach (tracked controller 2 m away)
    x, dev = _gt_case(rng, o, np.array([1.0, 0.92, 0.0]), 1.3)
    dev = dev.copy()
    dev[2, :3] += (1.5, 0.8, -1.2)
    add("unreachable_right_wrist", x, dev)
    # 3: predicted left elbow exactly on the shoulder-wrist axis (pole fallback), right knee too
    x, dev = _gt_case(rng, o, np.array([0.0, 0.9, 0.0]), 0.0)
    x = x.copy()
    wl = x[S._REL_START[20]:S._REL_START[20] + 3]
    sh = _shoulder_rel(x, o, 16)
    x[S._REL_START[18]:S._REL_START[18] + 3] = sh + 0.45 * (wl - sh)
    ar = x[S._REL_START[8]:S._REL_START[8] + 3]
    hip = _shoulder_rel(x, o, 2)
    x[S._REL_START[5]:S._REL_START[5] + 3] = hip + 0.5 * (ar - hip)
    add("mid_on_axis", x, dev, tracked=(0.0, 0.0))
    # 4: ankle target at the hip (rest-direction fallback + bend limit), left wrist beyond reach, masked
    x, dev = _gt_case(rng, o, np.array([0.2, 0.8, 0.4]), 3.0)
    x = x.copy()
    x[S._REL_START[7]:S._REL_START[7] + 3] = _shoulder_rel(x, o, 1)
    x[S._REL_START[20]:S._REL_START[20] + 3] = (-2.0, 0.5, 0.3)
    add("degenerate_targets", x, dev, tracked=(0.0, 1.0))
    # 5: raw network-like output: unnormalised rot6d, twist (cos, sin) off the unit circle, lengths off
    x, dev = _gt_case(rng, o, np.array([-1.0, 0.85, -0.3]), -0.9)
    x = x * rng.uniform(0.8, 1.25, size=X_DIM) + rng.normal(scale=0.03, size=X_DIM)
    add("raw_output", x, dev)
    # 6: all-zero sample (degenerate rot6d -> identity), controllers tracked
    x, dev = _gt_case(rng, o, np.array([0.0, 0.9, 0.0]), 2.0)
    add("zero_sample", np.zeros(X_DIM), dev)
    # 7: frame yaw near pi with a far origin, partial target weight irrelevant (defaults), both tracked
    x, dev = _gt_case(rng, o, np.array([5.0, 1.0, -7.0]), 3.1)
    add("far_origin_yaw_pi", x + rng.normal(scale=0.005, size=X_DIM), dev)
    # 8: the HMD 12 cm below and 5 cm beside the network's head: the anchor moves the torso, the knees bend
    x, dev = _gt_case(rng, o, np.array([0.4, 0.93, 0.2]), -0.6)
    add("hmd_below_head", x + rng.normal(scale=0.005, size=X_DIM), dev, hmd_shift=(0.05, -0.12, 0.0))
    # 9: the HMD 25 cm above: the legs cannot follow (reach clamp), the arms still reach their controllers
    x, dev = _gt_case(rng, o, np.array([-0.2, 0.9, -0.4]), 1.9)
    add("hmd_above_reach", x, dev, hmd_shift=(0.0, 0.25, 0.0))
    # 10: both ankle targets inside the legs' soft zone (99.5 % and 99.95 % of the leg's length): the default
    # soft reach eases them in (model.md step 4), so C# and Python must agree on SoftReach itself
    x, dev = _gt_case(rng, o, np.array([0.1, 0.95, 0.3]), 0.7)
    x = x.copy()
    for hip, knee, ankle, share in ((1, 4, 7, 0.995), (2, 5, 8, 0.9995)):
        pos_hip = _shoulder_rel(x, o, hip)
        s = S._REL_START[ankle]
        way = x[s:s + 3] - pos_hip
        reach = np.linalg.norm(o[knee]) + np.linalg.norm(o[ankle])
        x[s:s + 3] = pos_hip + way / np.linalg.norm(way) * share * reach
    add("ankles_in_soft_zone", x, dev)
    return o, out


def _shoulder_rel(x, o, joint):
    """Canonical position (relative to the pelvis) of a limb root (shoulder/hip) from x's torso rotations."""
    local = R.identity((1, 22))
    for j in S._ROT6D_JOINTS:
        s = S._ROT6D_START[j]
        local[0, j] = R.from_rot6d(_f32(x[s:s + 6]))
    pos, _ = B.fk(o, np.zeros((1, 3)), local)
    return pos[0, joint]


def expected(o, case):
    name, x, origin, yaw, ctrl, hmd = case
    x, origin, yaw, ctrl, hmd = _f32(x), _f32(origin), float(np.float32(yaw)), _f32(ctrl), _f32(hmd)
    args = (x[None], origin[None], np.array([yaw]), ctrl[None, :, 0:3], ctrl[None, :, 3:7], ctrl[None, :, 7], o)
    d = S.decode_in_frame(*args)
    head = S.head_from_hmd(hmd[None, :3], hmd[None, 3:], o)
    anchored = S.decode_in_frame(*args, None, head)
    return x, origin, yaw, ctrl, hmd, d, anchored


def write(out_dir: str = GOLDEN_DIR) -> str:
    o, cs = cases()
    entries = {"body_offsets": o.reshape(-1), "cases": np.array([len(cs)], dtype=np.int64)}
    names = []
    for i, case in enumerate(cs):
        x, origin, yaw, ctrl, hmd, d, anchored = expected(o, case)
        names.append(f"{i} {case[0]}")
        entries[f"frame_{i}"] = np.array([origin[0], origin[1], origin[2], yaw])
        entries[f"ctrl_{i}"] = ctrl.reshape(-1)
        entries[f"x0_{i}"] = x
        entries[f"positions_{i}"] = d["positions"][0].reshape(-1)
        entries[f"local_{i}"] = d["local_rot"][0].reshape(-1)
        entries[f"hmd_{i}"] = hmd
        entries[f"anchored_positions_{i}"] = anchored["positions"][0].reshape(-1)
        entries[f"anchored_local_{i}"] = anchored["local_rot"][0].reshape(-1)
    header = ("PoseDecoder golden vectors (Training~/egomdm_train/golden_decode.py); default IkSettings.\n"
              "Inputs are float32-exact. Cases: " + "; ".join(names))
    return write_golden(NAME, entries, header=header, directory=out_dir)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default=GOLDEN_DIR)
    print(write(ap.parse_args(argv).out))


if __name__ == "__main__":
    main()
