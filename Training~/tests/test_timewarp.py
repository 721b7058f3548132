"""Playback-speed augmentation (timewarp.py) and the trainer's style-val split."""
import numpy as np
import pytest

from egomdm_train import body as B
from egomdm_train import rotations as R
from egomdm_train import signals, timewarp
from egomdm_train.train import (SPLIT_STYLE_VAL, SPLIT_TRAIN, MotionData, gather_batch, set_aside_styles,
                                synthetic_data)


def _devices(times):
    """[n,3,7] devices moving at constant linear and angular velocity (so linear interpolation is exact for
    positions, and rotations turn at a constant rate about fixed axes)."""
    n = len(times)
    dev = np.zeros((n, 3, 7))
    for d, (p0, v, axis, rate) in enumerate((((0.0, 1.6, 0.0), (0.8, 0.05, 0.3), (0, 1, 0), 0.9),
                                             ((-0.3, 1.1, 0.2), (0.7, 0.2, 0.4), (1, 0, 0), 1.5),
                                             ((0.3, 1.2, 0.2), (0.9, -0.1, 0.2), (0, 0, 1), -1.1))):
        dev[:, d, :3] = np.asarray(p0) + np.outer(times, v)
        dev[:, d, 3:] = R.from_axis_angle(np.asarray(axis, dtype=np.float64), rate * times)
    return dev


def test_warped_cond_equals_the_cond_of_the_motion_played_faster():
    feats = B.body_features(B.default_offsets())
    dt = 1.0 / 60.0
    base = signals.compute_cond(_devices(np.arange(200) * dt), feats).astype(np.float32)
    for speed in (0.7, 1.0, 1.37):
        n = int((200 - 1 - 5) / speed)
        pos = timewarp.positions(5.0, speed, n)
        warped = timewarp.warp_cond(base, pos, speed)
        direct = signals.compute_cond(_devices(pos * dt), feats)
        # frame 0 of the direct cond has zero velocities (no previous frame): compare from frame 1
        err = np.abs(warped[1:] - direct[1:])
        # positions exact; rot6d and angular velocity interpolate a rotation linearly between 60 Hz frames
        assert err[:, timewarp.COND_VELOCITY].max() < 2e-3, speed
        assert err.max() < 2e-3, speed


def test_sample_rows_interpolates_linearly():
    rows = np.arange(12, dtype=np.float32).reshape(6, 2) ** 2
    np.testing.assert_array_equal(timewarp.sample_rows(rows, np.arange(6.0)), rows)
    np.testing.assert_allclose(timewarp.sample_rows(rows, np.array([0.5, 4.25])),
                               [(rows[0] + rows[1]) / 2, rows[4] + 0.25 * (rows[5] - rows[4])])
    np.testing.assert_array_equal(timewarp.sample_rows(rows, np.array([-3.0, 99.0])), rows[[0, 5]])


def test_draw_speed_is_log_uniform_within_bounds():
    rng = np.random.default_rng(0)
    s = np.array([timewarp.draw_speed(rng, 0.5, 2.0) for _ in range(20000)])
    assert s.min() >= 0.5 and s.max() <= 2.0
    assert abs(np.mean(np.log(s))) < 0.02          # symmetric in log: halving as likely as doubling
    assert abs(np.mean(s < 1.0) - 0.5) < 0.02
    assert timewarp.draw_speed(rng, 1.0, 1.0) == 1.0
    with pytest.raises(ValueError):
        timewarp.draw_speed(rng, 2.0, 1.0)
    assert timewarp.fit_speed(3.0, 100, 60) == pytest.approx(99 / 59)
    assert timewarp.fit_speed(0.5, 100, 60) == 0.5


def test_gather_batch_with_speeds_stays_inside_the_clip():
    data = synthetic_data(clips=8, seed=3, min_len=150, max_len=240)
    wins = np.array([[c, int(data.clip_len[c]) - 130] for c in data.clips(SPLIT_TRAIN)[:4]])
    seeds = [11, 12, 13, 14]
    plain = gather_batch(data, wins, 120, 30, seeds)
    same = gather_batch(data, wins, 120, 30, seeds, [1.0] * 4)
    for a, b in zip(plain, same):
        np.testing.assert_array_equal(a, b)
    cond, x, valid, cond_b, has_burn = gather_batch(data, wins, 120, 30, seeds, [1.6, 0.6, 1.3, 1.0])
    assert valid.sum(axis=1).tolist() == [120.0] * 4      # a fast window near the end moves back, not short
    assert np.all(np.isfinite(cond)) and np.all(np.isfinite(x))
    # a slow window's x changes less per frame than the original's
    c1 = int(wins[1, 0])
    s1 = int(data.clip_start[c1])
    orig_step = np.abs(np.diff(data.x[s1:s1 + int(data.clip_len[c1])], axis=0)).mean()
    assert np.abs(np.diff(x[1], axis=0)).mean() < 0.8 * orig_step
    assert has_burn[1] == 1.0 and np.abs(cond_b[1]).sum() > 0


def test_set_aside_styles_moves_train_clips_only():
    data = synthetic_data(clips=10, seed=1)
    data.clip_style = np.array(["a", "b"] * 5)
    before = data.clip_split.copy()
    moved = set_aside_styles(data, ["b"])
    assert moved == int(((before == SPLIT_TRAIN) & (data.clip_style == "b")).sum()) > 0
    assert np.all(data.clip_split[(before == SPLIT_TRAIN) & (data.clip_style == "b")] == SPLIT_STYLE_VAL)
    assert np.all(data.clip_split[before != SPLIT_TRAIN] == before[before != SPLIT_TRAIN])
    with pytest.raises(ValueError):
        set_aside_styles(data, ["nope"])
    assert set_aside_styles(MotionData(data.cond, data.x, data.clip_start, data.clip_len, data.clip_split), []) == 0
