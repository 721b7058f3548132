import numpy as np
import pytest

from egomdm_train import body as B
from egomdm_train import config as C
from egomdm_train import dataset as DS
from egomdm_train import grip_jitter as GJ
from egomdm_train import retarget
from egomdm_train import rotations as R
from egomdm_train import signals
from egomdm_train import train as T
from egomdm_train.layout import WRIST_IN_CONTROLLER


def _clip(seed, n=40):
    rng = np.random.default_rng(seed)
    t = np.arange(n)[:, None, None] / 60.0
    axis_angle = 0.15 * np.sin(2 * np.pi * 0.8 * t + rng.uniform(0, 6, size=(1, 22, 1))) * rng.normal(size=(1, 22, 3))
    angle = np.linalg.norm(axis_angle, axis=-1)
    q = R.from_axis_angle(axis_angle / np.maximum(angle, 1e-12)[..., None], angle)
    root = np.stack([0.5 * t[:, 0, 0], np.full(n, 0.95), np.zeros(n)], 1)
    return DS.clip_arrays(retarget.Motion(B.default_offsets(), q, root, 60.0))


@pytest.fixture(scope="module")
def data():
    clips = [_clip(1), _clip(2, 30), _clip(3, 35)]
    cat = {k: np.concatenate([c[k] for c in clips]) for k in ("cond", "x", "devices")}
    lens = np.array([len(c["cond"]) for c in clips])
    starts = np.concatenate([[0], np.cumsum(lens)[:-1]])
    return T.MotionData(cond=cat["cond"].copy(), x=cat["x"].copy(), clip_start=starts, clip_len=lens,
                        clip_split=np.array([0, 0, 1]), devices=cat["devices"])


def test_off_leaves_every_array_identical(data):
    cond, x = data.cond.copy(), data.x.copy()
    cfg = C.load_config(None)
    assert not cfg.devices.grip_jitter.enabled
    assert T.apply_grip_jitter(cfg, data) == 0
    np.testing.assert_array_equal(data.cond, cond)
    np.testing.assert_array_equal(data.x, x)
    assert T.apply_grip_jitter(cfg, T.synthetic_data(clips=4)) == 0  # off needs no device poses


def test_draws_stay_within_range_and_are_per_clip_and_hand():
    g = GJ.GripJitterConfig(position_cm=3.0, rotation_deg=20.0)
    dps, angles = [], []
    for c in range(300):
        dp, dq = GJ.draw(7, c, g)
        np.testing.assert_array_equal(dp, GJ.draw(7, c, g)[0])  # reproducible per clip
        dps.append(dp)
        angles.append(2 * np.degrees(np.arccos(np.clip(np.abs(dq[:, 3]), 0, 1))))
        np.testing.assert_allclose(np.linalg.norm(dq, axis=1), 1.0, atol=1e-12)
    dps, angles = np.array(dps), np.array(angles)
    assert np.all(np.abs(dps) <= 0.03) and np.abs(dps).max() > 0.028
    assert np.all(angles <= 20.0 + 1e-9) and angles.max() > 19.0
    assert not np.allclose(dps[:, 0], dps[:, 1])  # the two hands draw apart
    assert not np.allclose(dps[0], dps[1])        # and so do clips
    assert not np.allclose(GJ.draw(8, 0, g)[0], GJ.draw(7, 0, g)[0])


def test_jitter_is_constant_over_a_clip_and_keeps_the_wrist_in_the_world(data):
    d = T.MotionData(cond=data.cond.copy(), x=data.x.copy(), clip_start=data.clip_start, clip_len=data.clip_len,
                     clip_split=data.clip_split, devices=data.devices)
    cfg = C.load_config(None, {"seed": 5, "devices": {"grip_jitter": {"position_cm": 3, "rotation_deg": 20}}})
    assert T.apply_grip_jitter(cfg, d) == 2  # the two training clips; the held-out one keeps the nominal grip
    s2, n2 = int(d.clip_start[2]), int(d.clip_len[2])
    np.testing.assert_array_equal(d.cond[s2:s2 + n2], data.cond[s2:s2 + n2])
    np.testing.assert_array_equal(d.x[s2:s2 + n2], data.x[s2:s2 + n2])
    for c in (0, 1):
        s, n = int(d.clip_start[c]), int(d.clip_len[c])
        dp, dq = GJ.draw(5, c, cfg.devices.grip_jitter)
        dev = data.devices[s:s + n].astype(np.float64)
        jd = GJ.jitter_devices(dev, dp, dq)
        for k in range(2):
            q = R.normalize(dev[:, 1 + k, 3:])
            # The grip's displacement and turn, seen in the wrist frame, are the same on every frame.
            local = R.rotate(R.conj(q), jd[:, 1 + k, :3] - dev[:, 1 + k, :3])
            np.testing.assert_allclose(local, np.broadcast_to(dp[k], local.shape), atol=1e-6)
            turn = R.mul(R.conj(q), jd[:, 1 + k, 3:])
            turn *= np.sign(turn[:, 3:4])
            np.testing.assert_allclose(turn, np.broadcast_to(dq[k] * np.sign(dq[k, 3]), turn.shape), atol=1e-6)
            # The wrist the sample implies through the jittered controller is where it was.
            w = WRIST_IN_CONTROLLER + 3 * k
            before = dev[:, 1 + k, :3] + R.rotate(q, data.x[s:s + n, w:w + 3].astype(np.float64))
            after = jd[:, 1 + k, :3] + R.rotate(R.normalize(jd[:, 1 + k, 3:]), d.x[s:s + n, w:w + 3].astype(np.float64))
            np.testing.assert_allclose(after, before, atol=1e-5)
        # The condition is the jittered devices' condition: controllers changed, the HMD's part not.
        expected = signals.compute_cond(jd, data.cond[s, 47:69].astype(np.float64))
        np.testing.assert_allclose(d.cond[s:s + n], expected, atol=1e-5)
        np.testing.assert_allclose(d.cond[s:s + n, :15], data.cond[s:s + n, :15], atol=1e-5)  # float32 device poses
        assert np.abs(d.cond[s:s + n, 33:36] - data.cond[s:s + n, 33:36]).max() > 1e-3


def test_config_refuses_out_of_range():
    with pytest.raises(ValueError):
        C.load_config(None, {"devices": {"grip_jitter": {"position_cm": -1}}})
    with pytest.raises(ValueError):
        C.load_config(None, {"devices": {"grip_jitter": {"rotation_deg": 200}}})
    with pytest.raises(ValueError):
        T.apply_grip_jitter(C.load_config(None, {"devices": {"grip_jitter": {"position_cm": 2}}}), T.synthetic_data(clips=4))


def test_the_release_config_jitters_and_trains_on_the_release_cache_and_the_others_do_not():
    rel = C.load_config(C.resolve_path("Training~/configs/release.json"))
    assert rel.devices.grip_jitter.enabled and rel.devices.grip_jitter.position_cm == 3.0
    assert rel.devices.grip_jitter.rotation_deg == 20.0
    for name in ("default", "regression", "tiny"):
        assert not C.load_config(C.resolve_path(f"Training~/configs/{name}.json")).devices.grip_jitter.enabled
    # Apart from the jitter, its data and its name, the release recipe is the validation model's (default.json).
    d, r = C.to_dict(C.load_config(C.resolve_path("Training~/configs/default.json"))), C.to_dict(rel)
    assert d["cache"].endswith("dataset-v2.npz") and r["cache"].endswith("dataset-release.npz")
    for k in ("name", "devices", "cache"):
        d.pop(k), r.pop(k)
    assert d == r
