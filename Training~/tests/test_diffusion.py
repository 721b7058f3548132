import math
import os

import numpy as np
import pytest
import torch

from egomdm_train.diffusion import T, Schedule, cosine_alphabar, ddim_sample, ddim_taus
from egomdm_train.golden_format import GOLDEN_DIR, read_golden
from egomdm_train.sampling import frame_noise, pcg32_gaussians, pcg32_uints

KS = (1, 2, 5, 10, 50, 100, 1000)


def test_alphabar_matches_the_telescoped_closed_form():
    # Without clipping prod(1 - beta_i) telescopes to f(t+1)/f(0); only the last beta is clipped to 0.999.
    f = lambda t: math.cos(((t / T) + 0.008) / 1.008 * math.pi / 2) ** 2
    ab = cosine_alphabar()
    closed = np.array([f(t + 1) / f(0) for t in range(T - 1)])
    assert ab.shape == (T,)
    np.testing.assert_allclose(ab[:-1], closed, rtol=1e-12, atol=1e-15)
    assert ab[-1] == pytest.approx(ab[-2] * 0.001, rel=1e-12)
    assert np.all(np.diff(ab) < 0) and 0 < ab[-1] < ab[0] < 1


def test_taus_closed_form_and_examples():
    assert ddim_taus(5) == [199, 399, 599, 799, 999]
    assert ddim_taus(1) == [999]
    assert ddim_taus(1000) == list(range(1000))
    for k in KS:
        taus = ddim_taus(k)
        assert len(taus) == k and taus[-1] == 999 and all(b > a for a, b in zip(taus, taus[1:]))
    with pytest.raises(ValueError):
        ddim_taus(0)


def test_schedule_golden_file_is_current():
    g = read_golden(os.path.join(GOLDEN_DIR, "schedule.txt"))
    np.testing.assert_allclose(g["alphabar"], cosine_alphabar(), rtol=1e-12, atol=0)  # libm maths, written by repr
    for k in KS:
        np.testing.assert_array_equal(g[f"taus_{k}"], ddim_taus(k))


@pytest.mark.parametrize("k", KS)
def test_ddim_with_an_oracle_returns_the_clean_sample(k):
    gen = torch.Generator().manual_seed(k)
    clean = torch.randn(4, 125, generator=gen, dtype=torch.float64)
    noise = torch.randn(4, 125, generator=gen, dtype=torch.float64)
    calls = []

    def oracle(x, t):
        calls.append(float(t[0, 0]))
        return clean

    out = ddim_sample(oracle, noise, k)
    assert calls == [float(v) for v in reversed(ddim_taus(k))]
    torch.testing.assert_close(out, clean, rtol=0, atol=1e-9)


def test_ddim_stopped_after_j_calls_returns_the_jth_estimate():
    noise = torch.randn(2, 125, dtype=torch.float64)
    estimates = []

    def den(x, t):
        estimates.append(x * 0.5 + float(t[0, 0]))   # a different estimate at every call
        return estimates[-1]

    full = ddim_sample(den, noise, 5)
    every = list(estimates)
    for j in range(1, 6):
        estimates.clear()
        out = ddim_sample(den, noise, 5, calls=j)
        assert len(estimates) == j
        torch.testing.assert_close(out, every[j - 1], rtol=0, atol=0)
    torch.testing.assert_close(full, every[-1], rtol=0, atol=0)
    for bad in (0, 6):
        with pytest.raises(ValueError):
            ddim_sample(den, noise, 5, calls=bad)


def test_ddim_consistent_eps_denoiser_recovers_x0_from_its_own_noising():
    # A denoiser that knows eps: x0 = (x - sqrt(1-ab) eps)/sqrt(ab) along the DDIM path; checks the update
    # keeps eps fixed (eta = 0), so x after each step equals sqrt(ab_prev) x0 + sqrt(1-ab_prev) eps.
    ab = cosine_alphabar()
    x0 = torch.randn(3, 125, dtype=torch.float64)
    eps = torch.randn(3, 125, dtype=torch.float64)
    seen = []

    def den(x, t):
        tau = int(t[0, 0])
        expected = math.sqrt(ab[tau]) * x0 + math.sqrt(1 - ab[tau]) * eps
        seen.append(float((x - expected).abs().max()))
        return x0

    ddim_sample(den, math.sqrt(ab[999]) * x0 + math.sqrt(1 - ab[999]) * eps, 10)
    assert max(seen) < 1e-9


def test_q_sample_moments():
    s = Schedule()
    x0 = torch.full((20000, 1), 2.0)
    t = torch.full((20000,), 500, dtype=torch.long)
    xt = s.q_sample(x0, t, torch.randn(20000, 1, generator=torch.Generator().manual_seed(0)))
    ab = cosine_alphabar()[500]
    assert float(xt.mean()) == pytest.approx(2.0 * math.sqrt(ab), abs=0.03)
    assert float(xt.std()) == pytest.approx(math.sqrt(1 - ab), abs=0.03)


def _reference_uints(seed):
    # Written independently of sampling.py: a generator object stepping one output at a time.
    mod = 1 << 64

    def gen():
        inc = (0xDA3E39CB94B95BDB * 2 + 1) % mod
        state = inc % mod                       # next() from state 0 leaves state = inc
        state = (state + seed) % mod
        state = (state * 6364136223846793005 + inc) % mod
        while True:
            old = state
            state = (old * 6364136223846793005 + inc) % mod
            x = ((old ^ (old >> 18)) >> 27) % (1 << 32)
            r = old >> 59
            yield ((x >> r) | (x << (32 - r))) % (1 << 32) if r else x

    return gen()


def _reference_gaussians(seed, count):
    g = _reference_uints(seed)
    out = []
    for _ in range(count):
        u1, u2 = next(g) / 2 ** 32, next(g) / 2 ** 32
        out.append(math.sqrt(-2 * math.log(1 - u1)) * math.cos(2 * math.pi * u2))
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 1, 7, 42, 123456789, 2 ** 63 + 5])
def test_vectorised_pcg32_gaussians_match_a_stepwise_reference(seed):
    n = 9000  # crosses the 4096-draw block boundary several times
    ref = _reference_uints(seed)
    np.testing.assert_array_equal(pcg32_uints(seed, 2 * n), [next(ref) for _ in range(2 * n)])  # integers: exact
    _assert_gaussians_match(pcg32_gaussians(seed, n), _reference_gaussians(seed, n))


def _assert_gaussians_match(vectorised, scalar):
    # numpy's vectorised log and cos against the math module's scalar ones: a few ulps apart at most.
    np.testing.assert_allclose(vectorised, scalar, rtol=1e-12, atol=0)


def test_frame_noise_is_frame_after_frame_and_agrees_with_the_trainers_pcg32():
    from egomdm_train.rng import Pcg32
    rng = Pcg32(7)
    ref = np.array([rng.next_gaussian() for _ in range(3 * 125)], dtype=np.float32).reshape(3, 125)
    # float32 of vectorised against scalar float64 maths: one float32 ulp apart where the two straddle a rounding
    np.testing.assert_allclose(frame_noise(7, 3, refresh=1.0), ref, rtol=1e-6, atol=0)


def test_coherent_frame_noise_reuses_the_first_draw_and_mixes_by_the_documented_recursion():
    from egomdm_train.rng import Pcg32
    rng = Pcg32(7)
    fresh = np.array([rng.next_gaussian() for _ in range(4 * 125)], dtype=np.float32).reshape(4, 125)
    frozen = frame_noise(7, 4)                     # default refresh 0: one draw for every frame
    for t in range(4):
        np.testing.assert_array_equal(frozen[t], frozen[0])           # the same draw, bit for bit
    np.testing.assert_allclose(frozen[0], fresh[0], rtol=1e-6, atol=0)  # vectorised against scalar maths
    r = 0.3
    mixed = frame_noise(7, 4, refresh=r)
    expect = fresh[0].copy()
    np.testing.assert_allclose(mixed[0], expect, rtol=1e-6, atol=0)
    for t in range(1, 4):
        # independent reference in float64, compared at float32 precision
        expect = np.sqrt(1 - r) * expect.astype(np.float64) + np.sqrt(r) * fresh[t].astype(np.float64)
        np.testing.assert_allclose(mixed[t], expect, rtol=0, atol=1e-5)
        expect = mixed[t]
    # unit variance is kept: over many frames the marginal std stays about 1
    long = frame_noise(11, 400, refresh=0.5)
    assert 0.9 < float(long[200:].std()) < 1.1


def test_the_gaussians_comparison_holds_with_transcendentals_one_ulp_off(transcendentals_one_ulp_off):
    # What a CPU with another SIMD code path in numpy gives (AVX-512 here, AVX2 or SSE there).
    _assert_gaussians_match(pcg32_gaussians(7, 9000), _reference_gaussians(7, 9000))
    from egomdm_train.rng import Pcg32
    rng = Pcg32(7)
    ref = np.array([rng.next_gaussian() for _ in range(2 * 125)], dtype=np.float32).reshape(2, 125)
    np.testing.assert_allclose(frame_noise(7, 2, refresh=1.0), ref, rtol=1e-6, atol=0)
