import numpy as np

from egomdm_train import golden_signals, signals
from egomdm_train import rotations as R
from egomdm_train.golden_format import assert_matches_committed


def _random_devices(n, seed=0):
    rs = np.random.default_rng(seed)
    dev = np.zeros((n, 3, 7))
    dev[:, :, :3] = np.cumsum(rs.normal(0, 0.02, (n, 3, 3)), axis=0) + [0.2, 1.5, -0.3]
    w = np.cumsum(rs.normal(0, 0.1, (n, 3, 3)), axis=0)
    dev[:, :, 3:] = R.from_rotvec(w)
    return dev


def test_invariant_to_global_yaw_and_translation():
    dev = _random_devices(40)
    feats = np.linspace(0.1, 2.0, 22)
    tracked = np.ones((40, 3), dtype=bool)
    tracked[10:14, 2] = False
    base = signals.compute_cond(dev, feats, tracked, dtype=np.float64)
    yq = R.yaw(1.234)
    moved = dev.copy()
    moved[:, :, :3] = R.rotate(yq, dev[:, :, :3]) + np.array([3.0, 0.0, -7.0])
    moved[:, :, 3:] = R.mul(yq, dev[:, :, 3:])
    np.testing.assert_allclose(signals.compute_cond(moved, feats, tracked, dtype=np.float64), base, atol=1e-9)
    # a vertical shift is not a symmetry: the head height is a feature
    lifted = dev.copy()
    lifted[:, :, 1] += 0.5
    assert abs(signals.compute_cond(lifted, feats, tracked, dtype=np.float64)[0, 1] - base[0, 1] - 0.5) < 1e-9


def test_layout_and_closed_form_velocities():
    n = 5
    dev = np.zeros((n, 3, 7))
    t = np.arange(n) / 60.0
    omega = 2.0  # rad/s about +Y for the head: heading turns, canonical angvel stays (0, 2, 0)
    dev[:, 0, 3:] = R.yaw(omega * t)
    dev[:, 0, :3] = np.stack([0.5 * t, np.full(n, 1.6), np.zeros(n)], axis=-1)
    dev[:, 1, 3:] = R.from_axis_angle([1.0, 0.0, 0.0], 3.0 * t)
    dev[:, 1, :3] = [-0.3, 1.0, 0.2]
    dev[:, 2, 3:] = R.IDENTITY
    dev[:, 2, :3] = [0.3, 1.0, 0.2]
    c = signals.compute_cond(dev, np.arange(22), dtype=np.float64)
    assert c.shape == (n, 69)
    assert np.all(c[0, [9, 10, 11, 12, 13, 14, 21, 22, 23, 30, 31, 32, 36, 37, 38, 42, 43, 44]] == 0)
    np.testing.assert_allclose(c[1:, 12:15], [[0.0, omega, 0.0]] * (n - 1), atol=1e-9)
    # head linvel (0.5, 0, 0) world seen in the canonical frame that has turned by yaw
    for k in range(1, n):
        want = R.rotate(R.conj(R.yaw(omega * t[k])), np.array([0.5, 0.0, 0.0]))
        np.testing.assert_allclose(c[k, 9:12], want, atol=1e-9)
    # left controller spins about world X; canonical axis is X turned by -yaw
    for k in range(1, n):
        want = R.rotate(R.conj(R.yaw(omega * t[k])), np.array([3.0, 0.0, 0.0]))
        np.testing.assert_allclose(c[k, 21:24], want, atol=1e-9)
    # rot6d = first two matrix columns of the canonical rotation
    m = R.to_matrix(R.mul(R.conj(R.yaw(omega * t[3])), dev[3, 1, 3:]))
    np.testing.assert_allclose(c[3, 15:21], np.concatenate([m[:, 0], m[:, 1]]), atol=1e-12)
    np.testing.assert_allclose(c[:, 45:47], 1.0)
    np.testing.assert_allclose(c[:, 47:69], np.tile(np.arange(22), (n, 1)))
    assert np.all(c[:, [0, 2]] == 0)  # the HMD is the canonical origin (horizontally)


def test_untracked_and_reset_rules():
    dev = _random_devices(12, seed=3)
    tracked = np.ones((12, 3), dtype=bool)
    tracked[4:6, 1] = False
    reset = np.zeros(12, dtype=bool)
    reset[8] = True
    c = signals.compute_cond(dev, np.zeros(22), tracked, reset, dtype=np.float64)
    assert np.all(c[4:6, 33:39] == 0) and np.all(c[4:6, 45] == 0)
    assert np.all(c[6, 36:39] == 0) and np.all(c[6, 33:36] != 0)
    assert np.all(c[8, [9, 10, 11, 12, 13, 14, 21, 22, 23, 30, 31, 32, 36, 37, 38, 42, 43, 44]] == 0)
    assert np.any(c[9, 9:15] != 0)


def test_degenerate_input_gives_finite_output():
    dev = np.zeros((3, 3, 7))  # zero quaternions and identical positions
    dev[1, 0, :3] = np.nan
    c = signals.compute_cond(np.nan_to_num(dev), np.zeros(22))
    assert np.all(np.isfinite(c))


def test_committed_golden_files_are_current(tmp_path):
    golden_signals.write(str(tmp_path))
    _assert_signal_goldens_match(str(tmp_path))


def _assert_signal_goldens_match(fresh_dir):
    # The generator's integers and the masks are exact; the Gaussians and the signals are float64 maths.
    assert_matches_committed("rng.txt", fresh_dir, rtol=1e-12, exact=("seed_",))
    assert_matches_committed("masking.txt", fresh_dir, rtol=0.0, exact=("",))
    assert_matches_committed("signals.txt", fresh_dir, rtol=1e-12)


def test_signal_goldens_hold_with_transcendentals_one_ulp_off(tmp_path, transcendentals_one_ulp_off):
    golden_signals.write(str(tmp_path))
    _assert_signal_goldens_match(str(tmp_path))


def test_golden_recording_has_the_promised_features():
    dev, tracked = golden_signals.synthetic_recording()
    assert dev.shape == (20, 3, 7) and (~tracked[:, 2]).sum() >= 3
    up = R.rotate(dev[:, 0, 3:], np.array([0.0, 1.0, 0.0]))
    fwd = R.rotate(dev[:, 0, 3:], np.array([0.0, 0.0, 1.0]))
    k = golden_signals.PITCH_PAST_VERTICAL_FRAME
    heading = np.arctan2(fwd[:, 0] - fwd[:, 1] * up[:, 0], fwd[:, 2] - fwd[:, 1] * up[:, 2])
    assert np.degrees(np.abs(heading[-1] - heading[0])) > 60  # it turns
    # past vertical: the view points up and the HMD's up vector has a backward component
    back = -np.array([np.sin(heading[k]), 0.0, np.cos(heading[k])])
    assert fwd[k, 1] > 0.9 and np.dot(up[k], back) > 0.1
