import numpy as np
import pytest
import torch

from egomdm_train.loss import masked_mean_with_velocity, third_difference

torch.set_num_threads(1)


def _sum_last(d2):
    return d2.sum(-1)


def _series(f, n=12):
    t = torch.arange(n, dtype=torch.float64)
    return f(t).reshape(1, n, 1)


def test_the_third_difference_of_a_cubic_is_six_times_its_leading_coefficient():
    c = 0.37
    j = third_difference(_series(lambda t: c * t ** 3 - 2.0 * t ** 2 + t - 5.0))
    assert j.shape == (1, 9, 1)
    assert torch.allclose(j, torch.full_like(j, 6.0 * c), atol=1e-9)


def test_the_jerk_term_adds_the_mean_squared_third_difference_of_the_error():
    target = _series(lambda t: torch.sin(t))
    c = 0.05
    pred = target + _series(lambda t: c * t ** 3)
    valid = torch.ones(1, 12, dtype=torch.float64)
    without = masked_mean_with_velocity(pred, target, valid, _sum_last, 0.0)
    with_jerk = masked_mean_with_velocity(pred, target, valid, _sum_last, 0.0, w_jerk=2.0)
    assert float(with_jerk[1]) == float(without[1])  # the main and velocity terms are untouched
    assert float(with_jerk[0] - without[0]) == pytest.approx(2.0 * (6.0 * c) ** 2, rel=1e-9)


def test_a_quadratic_error_has_no_jerk_and_padding_is_left_out():
    target = _series(lambda t: torch.cos(0.3 * t))
    pred = target + _series(lambda t: 0.2 * t ** 2 - t)  # slow drift: velocity error, no jerk
    valid = torch.ones(1, 12, dtype=torch.float64)
    base = float(masked_mean_with_velocity(pred, target, valid, _sum_last, 1.0)[0])
    assert float(masked_mean_with_velocity(pred, target, valid, _sum_last, 1.0, w_jerk=5.0)[0]) == \
        pytest.approx(base, rel=1e-12)
    # a spike in a padded frame (valid 0) must not reach the jerk term through any of its four windows,
    # whether the padding trails the window or leads it (then the windows that hold it end on valid frames)
    for padded, spike in ((slice(10, None), 10), (slice(0, 2), 1)):
        valid = torch.ones(1, 12, dtype=torch.float64)
        valid[0, padded] = 0.0
        spiked = pred.clone()
        spiked[0, spike] += 100.0
        a = masked_mean_with_velocity(pred, target, valid, _sum_last, 0.0, w_jerk=1.0)[0]
        b = masked_mean_with_velocity(spiked, target, valid, _sum_last, 0.0, w_jerk=1.0)[0]
        assert float(a) == pytest.approx(float(b), rel=1e-12)


def test_the_jerk_term_penalises_high_frequencies_far_above_slow_ones():
    """An error cos(w t) has third differences of amplitude |2 sin(w/2)|^3 (closed form): a one-frame
    alternation (what Jitter sees) costs 64 times its squared amplitude, a half-second wave almost nothing."""
    n = 240
    t = torch.arange(n, dtype=torch.float64)
    valid = torch.ones(1, n, dtype=torch.float64)
    zero = torch.zeros(1, n, 1, dtype=torch.float64)
    costs = {}
    for w in (np.pi, np.pi / 30):
        err = torch.cos(w * t).reshape(1, n, 1)
        total = masked_mean_with_velocity(err, zero, valid, _sum_last, 0.0, w_jerk=1.0)[0]
        main = masked_mean_with_velocity(err, zero, valid, _sum_last, 0.0)[0]
        costs[w] = float(total - main)
        assert costs[w] == pytest.approx((2.0 * np.sin(w / 2)) ** 6 * float(main), rel=0.02)
    assert costs[np.pi] > 1e4 * costs[np.pi / 30]
