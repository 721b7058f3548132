import numpy as np
import pytest
import torch

from egomdm_train.config import ModelConfig, load_config
from egomdm_train.model import EgoMDM, count_parameters, gru_step, normalisation_stats, parameter_split
from egomdm_train.sampling import frame_noise, load_model, predict_sequence
from egomdm_train.diffusion import ddim_sample

torch.set_num_threads(1)
TINY = ModelConfig(emb_rest=16, emb_pos=8, emb_body=8, hidden=24, width=32, blocks=1, temb=16, temb_hidden=16)


def _model(mode="diffusion", seed=0):
    torch.manual_seed(seed)
    cfg = ModelConfig(**{**TINY.__dict__, "mode": mode})
    rng = np.random.default_rng(seed)
    cs = rng.uniform(0.3, 1.2, 69)
    cs[45:47] = 1
    return EgoMDM(cfg, rng.normal(0, 0.2, 69), cs, rng.normal(0, 0.1, 125), rng.uniform(0.1, 0.6, 125)).eval()


def _cond(n, seed=1):
    rng = np.random.default_rng(seed)
    c = rng.normal(size=(n, 69)).astype(np.float32)
    c[:, 45:47] = 1.0
    return c


def test_plain_op_gru_cell_equals_torch_gru():
    torch.manual_seed(0)
    gru = torch.nn.GRU(11, 7, batch_first=True)
    x = torch.randn(3, 25, 11)
    h0 = torch.randn(3, 7)
    ref, _ = gru(x, h0.unsqueeze(0))
    h = h0
    for t in range(25):
        h = gru_step(x[:, t], h, gru.weight_ih_l0, gru.weight_hh_l0, gru.bias_ih_l0, gru.bias_hh_l0)
        torch.testing.assert_close(h, ref[:, t], rtol=0, atol=1e-5)


def test_encoder_step_by_step_equals_the_window_encoder():
    m = _model()
    cond = torch.from_numpy(_cond(40))
    cond[10:20, 45] = 0.0
    with torch.no_grad():
        ctx_seq, h_last = m.encode_sequence(cond[None])
        h = torch.zeros(1, m.hidden)
        for t in range(40):
            ctx, h = m.encoder_step(cond[t:t + 1], h)
            torch.testing.assert_close(ctx[0], ctx_seq[0, t], rtol=0, atol=1e-5)
    torch.testing.assert_close(h[0], h_last[0], rtol=0, atol=1e-5)


def test_outlier_inputs_are_clamped_not_propagated():
    m = _model()
    cond = _cond(1)
    far = cond.copy()
    far[0, 0] = 1e6
    farther = cond.copy()
    farther[0, 0] = 1e9
    h = torch.zeros(1, m.hidden)
    with torch.no_grad():
        a = m.encoder_step(torch.from_numpy(far), h)
        b = m.encoder_step(torch.from_numpy(farther), h)
    torch.testing.assert_close(a[0], b[0], rtol=0, atol=0)
    assert torch.isfinite(a[0]).all() and float(a[1].abs().max()) <= 1.0


def test_a_masked_controller_position_has_no_influence():
    m = _model()
    cond = _cond(1)
    cond[0, 45] = 0.0  # left masked
    other = cond.copy()
    other[0, 33:39] += 5.0
    h = torch.zeros(1, m.hidden)
    with torch.no_grad():
        a = m.encoder_step(torch.from_numpy(cond), h)[0]
        b = m.encoder_step(torch.from_numpy(other), h)[0]
        other[0, 45] = 1.0  # tracked: the same change now matters
        c = m.encoder_step(torch.from_numpy(other), h)[0]
    torch.testing.assert_close(a, b, rtol=0, atol=0)
    assert float((a - c).abs().max()) > 1e-3


def test_default_size_is_in_the_latency_budget():
    m = EgoMDM(load_config().model)
    enc, den = parameter_split(m)
    assert 600_000 <= count_parameters(m) <= 800_000
    assert den < 450_000  # the denoiser runs K = 5 times per frame


def test_normalisation_stats_keep_mask_flags_raw_and_floor_std():
    rng = np.random.default_rng(0)
    cond = rng.normal(2.0, 3.0, size=(5000, 69)).astype(np.float32)
    cond[:, 45:47] = rng.integers(0, 2, size=(5000, 2))
    cond[:, 50] = 1.7  # constant bone length
    x = rng.normal(size=(5000, 125)).astype(np.float32)
    cm, cs, xm, xs = normalisation_stats(cond, x)
    assert np.all(cm[45:47] == 0) and np.all(cs[45:47] == 1)
    assert cs[50] == pytest.approx(1e-2) and cm[50] == pytest.approx(1.7)
    np.testing.assert_allclose(cs[0], 3.0, rtol=0.05)
    np.testing.assert_allclose(xm, x.mean(0), atol=1e-5)


def test_predict_sequence_is_the_online_frame_by_frame_run():
    m = _model()
    cond = _cond(12)
    out = predict_sequence(m, cond, steps=5, seed=7, noise_refresh=0.5)
    noise = torch.from_numpy(frame_noise(7, 12, 0.5))
    h = torch.zeros(1, m.hidden)
    with torch.no_grad():
        for t in range(12):
            ctx, h = m.encoder_step(torch.from_numpy(cond[t:t + 1]), h)
            x0 = ddim_sample(lambda x, tt: m.denoise(x, tt, ctx), noise[t:t + 1], 5)
            np.testing.assert_allclose(out[t], m.denormalise_x(x0)[0].numpy(), rtol=0, atol=2e-5)
    assert out.shape == (12, 125) and out.dtype == np.float32


def test_predict_sequence_seeds_and_regression_mode():
    m = _model()
    cond = _cond(6)
    a, b = predict_sequence(m, cond, 5, 1), predict_sequence(m, cond, 5, 1)
    np.testing.assert_array_equal(a, b)
    assert np.abs(a - predict_sequence(m, cond, 5, 2)).max() > 1e-4
    r = _model("regression")
    ra, rb = predict_sequence(r, cond, 5, 1), predict_sequence(r, cond, 50, 9)
    np.testing.assert_array_equal(ra, rb)  # one call with x = 0, t = 0: no noise, no steps
    with torch.no_grad():
        ctx, _ = r.encode_sequence(torch.from_numpy(cond)[None])
        ref = r.denormalise_x(r.denoise(torch.zeros(1, 6, 125), torch.zeros(1, 6, 1), ctx))[0].numpy()
    np.testing.assert_allclose(ra, ref, atol=1e-6)


def test_predict_sequence_bad_input_fallbacks():
    m = _model()
    assert predict_sequence(m, np.zeros((0, 69), np.float32), 5, 0).shape == (0, 125)
    cond = _cond(3)
    cond[1, 0] = np.nan
    assert np.all(np.isfinite(predict_sequence(m, cond, 5, 0)))
    with pytest.raises(ValueError):
        predict_sequence(m, np.zeros((3, 68), np.float32), 5, 0)


def test_load_model_from_run_folder(tmp_path):
    from egomdm_train.config import TrainConfig, to_dict
    m = _model()
    cfg = TrainConfig()
    cfg.model = m.cfg
    torch.save({"config": to_dict(cfg), "model": m.state_dict()}, tmp_path / "last.pt")
    loaded = load_model(str(tmp_path))
    cond = _cond(4)
    np.testing.assert_array_equal(predict_sequence(loaded, cond, 5, 3), predict_sequence(m, cond, 5, 3))
    with pytest.raises(FileNotFoundError):
        load_model(str(tmp_path / "missing"))


def test_signal_scale_is_sqrt_alphabar_and_mutes_pure_noise():
    from egomdm_train.diffusion import cosine_alphabar
    from egomdm_train.model import signal_scale
    t = torch.arange(1000, dtype=torch.float32).unsqueeze(-1)
    np.testing.assert_allclose(signal_scale(t)[:, 0].numpy(), np.sqrt(cosine_alphabar()), atol=1e-4)
    m = _model()
    ctx = torch.randn(2, m.ctx_dim)
    t999 = torch.full((2, 1), 999.0)
    with torch.no_grad():
        a = m.denoise(torch.randn(2, 125), t999, ctx)
        b = m.denoise(torch.randn(2, 125) * 5, t999, ctx)
    torch.testing.assert_close(a, b, rtol=0, atol=1e-6)


def test_checkpoints_from_before_input_scaling_load_unscaled(tmp_path):
    from egomdm_train.config import TrainConfig, to_dict
    m = _model()
    cfg = to_dict(TrainConfig())
    cfg["model"] = dict(m.cfg.__dict__)
    del cfg["model"]["input_scaling"]
    torch.save({"config": cfg, "model": m.state_dict()}, tmp_path / "mid.pt")   # scaling, before the key
    assert load_model(str(tmp_path / "mid.pt")).cfg.input_scaling == "sqrt_alphabar"
    del cfg["shared_t"]
    torch.save({"config": cfg, "model": m.state_dict()}, tmp_path / "old.pt")
    assert load_model(str(tmp_path / "old.pt")).cfg.input_scaling == "none"
    cfg["model"] = dict(m.cfg.__dict__)
    torch.save({"config": cfg, "model": m.state_dict()}, tmp_path / "new.pt")
    assert load_model(str(tmp_path / "new.pt")).cfg.input_scaling == "sqrt_alphabar"
