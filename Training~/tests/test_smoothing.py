import numpy as np
import pytest

from egomdm_train import golden_filter as G
from egomdm_train import sample as S
from egomdm_train import smoothing as F
from egomdm_train.golden_format import assert_matches_committed

DT = F.TICK_SECONDS


def _a(fc):
    return 1.0 / (1.0 + 1.0 / (2.0 * np.pi * fc) / DT)


def test_a_constant_stays_constant():
    for c in (0.0, 1.25, -3.7):
        y = F.one_euro(np.full(200, c), DT, 1.0, 2.0, 1.0)
        np.testing.assert_allclose(y, c, rtol=1e-6, atol=1e-7)


def test_without_beta_a_step_follows_the_first_order_low_pass():
    x = np.ones(120)
    x[0] = 0.0
    y = F.one_euro(x, DT, 1.5, 0.0, 1.0)
    n = np.arange(120)
    np.testing.assert_allclose(y, 1.0 - (1.0 - _a(1.5)) ** n, atol=1e-5)


def test_on_a_ramp_the_cutoff_rises_with_speed():
    lags = []
    for v in (0.05, 0.5, 2.0):
        a = _a(1.0)
        for _ in range(200):
            a = _a(1.0 + 0.8 * v / a)
        x = v * np.arange(1200) * DT
        y = F.one_euro(x, DT, 1.0, 0.8, 1.0)
        lag = v * DT * (1 - a) / a
        assert abs((x[-1] - y[-1]) - lag) < 2e-3 * lag + 1e-6
        lags.append(lag / v)
    assert lags[0] > lags[1] > lags[2]


def test_causal_and_nan_restarts():
    rng = np.random.default_rng(1)
    a = rng.normal(size=100)
    b = a.copy()
    b[60:] += 10
    ya, yb = F.one_euro(a), F.one_euro(b)
    np.testing.assert_array_equal(ya[:60], yb[:60])
    assert ya[60] != yb[60]
    c = np.ones(10)
    c[5] = np.nan
    c[6] = 7.0
    y = F.one_euro(c)
    assert np.isnan(y[5]) and y[6] == np.float32(7.0)


def test_settings_parse_and_sanitise():
    assert not F.OutputFilter.parse("off").enabled
    f = F.OutputFilter.parse("1.5,0.3")
    assert f.enabled and f.min_cutoff == 1.5 and f.beta == 0.3 and f.derivative_cutoff == 1.0
    assert F.OutputFilter.parse("2,0,3").derivative_cutoff == 3.0
    for bad in ("x", "1", "0,1", "1,-1", "1,1,0", "nan,1"):
        with pytest.raises(ValueError):
            F.OutputFilter.parse(bad)
    s = F.OutputFilter(True, float("nan"), -1.0, 1e9).sanitized()
    assert (s.min_cutoff, s.beta, s.derivative_cutoff) == (4.0, 20.0, F.MAX_CUTOFF)


def test_decode_session_filters_only_when_enabled():
    rng = np.random.default_rng(3)
    n = 30
    x = np.zeros((n, S.X_DIM))
    x[:, 5] = 0.9
    x += 0.01 * rng.normal(size=x.shape)
    dev = np.zeros((n, 3, 7))
    dev[:, :, 6] = 1.0
    dev[:, 0, :3] = np.stack([0.02 * np.arange(n), np.full(n, 1.6), np.zeros(n)], 1)
    from egomdm_train import body as B
    o = B.default_offsets()
    off = S.decode_session(x, dev, np.ones((n, 2)), o)["positions"]
    explicit_off = S.decode_session(x, dev, np.ones((n, 2)), o, S.IkSettings(output_filter=F.OutputFilter(False, 2, 2, 2)))
    np.testing.assert_array_equal(off, explicit_off["positions"])
    on = S.decode_session(x, dev, np.ones((n, 2)), o, S.IkSettings(output_filter=F.OutputFilter(True, 1.0, 0.5)))
    assert not np.array_equal(on["positions"], off)
    np.testing.assert_allclose(on["positions"][0], off[0], atol=1e-6)  # the first frame passes (float32 round trip)


def test_golden_filter_file_is_reproducible(tmp_path):
    G.write(str(tmp_path))
    fresh = assert_matches_committed(G.NAME, str(tmp_path), rtol=1e-6, exact=("frames", "nan_frame", "sample_frames"))
    assert np.all(np.isfinite(np.concatenate(list(fresh.values()))))
    sig = fresh["signals"].reshape(-1, 4)
    for i in range(len(G.PARAMS)):
        assert (fresh[f"filtered_{i}"].reshape(-1, 4)[:, 1:] != sig[:, 1:]).mean() > 0.5


def test_golden_filter_comparison_holds_with_transcendentals_one_ulp_off(tmp_path, transcendentals_one_ulp_off):
    G.write(str(tmp_path))
    assert_matches_committed(G.NAME, str(tmp_path), rtol=1e-6, exact=("frames", "nan_frame", "sample_frames"))
