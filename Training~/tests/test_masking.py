import numpy as np

from egomdm_train import masking, signals
from egomdm_train.rng import Pcg32


def test_window_statistics_over_100000_draws():
    rng = Pcg32(1234)
    n = 120
    modes = np.zeros(3, dtype=np.int64)
    lengths = []
    for _ in range(100_000):
        mode, (ls, ll), (rs, rl) = masking.draw_window(rng, n)
        modes[mode] += 1
        if mode == masking.MODE_SEGMENTS:
            lengths += [ll, rl]
            assert 0 <= ls and ls + ll <= n and 0 <= rs and rs + rl <= n
    frac = modes / modes.sum()
    # binomial sd for 100k draws is about 0.0015
    assert abs(frac[masking.MODE_BOTH] - 0.1) < 0.006
    assert abs(frac[masking.MODE_NONE] - 0.6) < 0.006
    assert abs(frac[masking.MODE_SEGMENTS] - 0.3) < 0.006
    lengths = np.array(lengths)
    assert abs(lengths.mean() - 30.0) < 0.2
    assert abs(lengths.std() - 10.0) < 0.2


def test_window_masks_follow_draws_and_short_windows_clamp():
    for seed in range(40):
        mode, (ls, ll), (rs, rl) = masking.draw_window(Pcg32(seed), 5)
        left, right = masking.mask_window(Pcg32(seed), 5)
        if mode == masking.MODE_BOTH:
            assert left.sum() == 0 and right.sum() == 0
        elif mode == masking.MODE_NONE:
            assert left.sum() == 5 and right.sum() == 5
        else:
            assert 1 <= ll <= 5 and 5 - left.sum() == ll and left[ls:ls + ll].sum() == 0
            assert 5 - right.sum() == rl
    left, right = masking.mask_window(Pcg32(0), 0)
    assert left.size == 0 and right.size == 0


def test_sequence_continues_one_rng_over_windows():
    rng = Pcg32(5)
    left, right = masking.mask_sequence(rng, 300)
    ref = Pcg32(5)
    parts = [masking.mask_window(ref, k) for k in (120, 120, 60)]
    np.testing.assert_array_equal(left, np.concatenate([p[0] for p in parts]))
    np.testing.assert_array_equal(right, np.concatenate([p[1] for p in parts]))
    assert rng.state == ref.state


def test_apply_mask_equals_signals_with_untracked_controllers():
    rs = np.random.default_rng(0)
    n = 30
    dev = np.zeros((n, 3, 7))
    dev[:, :, :3] = np.cumsum(rs.normal(0, 0.01, (n, 3, 3)), axis=0) + [0.0, 1.5, 0.0]
    q = rs.normal(size=(n, 3, 4))
    dev[:, :, 3:] = q / np.linalg.norm(q, axis=-1, keepdims=True)
    feats = np.linspace(0.1, 2.0, 22)
    mask = np.ones((n, 2), dtype=np.float32)
    mask[5:9, 0] = 0
    mask[20:, 1] = 0
    mask[0, 1] = 0
    tracked = np.ones((n, 3), dtype=bool)
    tracked[:, 1:] = mask > 0.5
    got = masking.apply_mask(signals.compute_cond(dev, feats), mask)
    want = signals.compute_cond(dev, feats, tracked)
    np.testing.assert_allclose(got, want, atol=1e-6)
    assert np.all(got[9, 36:39] == 0) and np.any(got[10, 36:39] != 0)  # first tracked frame after a gap
    assert np.all(got[5:9, 33:39] == 0) and np.all(got[5:9, 45] == 0) and np.all(got[10:20, 46] == 1)
