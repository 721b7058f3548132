import os

import numpy as np
import pytest
import torch

from egomdm_train.config import load_config, resolve_path
from egomdm_train.diffusion import Schedule
from egomdm_train.noising import own_estimate_inputs
from egomdm_train.train import (SPLIT_TRAIN, block_weights, build_model, epoch_windows, gather_batch,
                                load_cache, mask_seed_for, synthetic_data, train, weighted_loss)
from egomdm_train.sampling import load_checkpoint, load_model

torch.set_num_threads(1)
TINY = resolve_path("Training~/configs/tiny.json")


def _cfg(**over):
    return load_config(TINY, over)


def _fixed_batch_loss(model, data, cfg):
    wins = epoch_windows(data, cfg.window, 99, 0)[:8]
    cond, x, valid, _, _ = gather_batch(data, wins, cfg.window, 0, [mask_seed_for(cfg, 0, i) for i in range(8)])
    with torch.no_grad():
        ctx, _ = model.encode_sequence(torch.from_numpy(cond))
        x0n = model.normalise_x(torch.from_numpy(x))
        g = torch.Generator().manual_seed(0)
        t = torch.randint(0, 1000, x0n.shape[:-1], generator=g)
        xt = Schedule().q_sample(x0n, t, torch.randn(x0n.shape, generator=g))
        pred = model.denoise(xt, t.float().unsqueeze(-1), ctx)
        return float(weighted_loss(pred, x0n, torch.from_numpy(valid), block_weights(cfg), 0.0)[0])


def test_a_few_training_steps_lower_the_loss(tmp_path):
    cfg = _cfg(lr=3e-3)
    data = synthetic_data(clips=12, seed=0, min_len=40, max_len=90)
    torch.manual_seed(cfg.seed)
    before = _fixed_batch_loss(build_model(cfg, data), data, cfg)
    summary = train(cfg, data, str(tmp_path), max_steps=60, quiet=True)
    after = _fixed_batch_loss(load_model(str(tmp_path / "last.pt")), data, cfg)
    assert after < 0.8 * before, (before, after)
    assert os.path.isfile(tmp_path / "best.pt") and os.path.isfile(tmp_path / "log.jsonl")
    assert summary["steps"] == 60 and summary["final_eval"]["heldout_cm"] is not None


def test_resume_continues_exactly(tmp_path):
    cfg = _cfg()
    data = synthetic_data(clips=8, seed=1, min_len=40, max_len=80)
    train(cfg, data, str(tmp_path / "a"), max_steps=12, quiet=True)
    train(cfg, data, str(tmp_path / "b"), max_steps=6, quiet=True)
    train(cfg, data, str(tmp_path / "b"), max_steps=12, resume=True, quiet=True)
    a = load_checkpoint(str(tmp_path / "a" / "last.pt"))
    b = load_checkpoint(str(tmp_path / "b" / "last.pt"))
    assert a["step"] == b["step"] == 12
    for k in a["model"]:
        torch.testing.assert_close(a["model"][k], b["model"][k], rtol=0, atol=1e-6)


def test_time_budget_ends_cleanly_with_checkpoints(tmp_path):
    cfg = _cfg()
    data = synthetic_data(clips=6, seed=2, min_len=40, max_len=60)
    summary = train(cfg, data, str(tmp_path), minutes=0.02, quiet=True)
    assert summary["elapsed_min"] < 0.5 and summary["steps"] > 0
    assert os.path.isfile(tmp_path / "last.pt") and os.path.isfile(tmp_path / "best.pt")


def test_windows_masks_and_padding():
    cfg = _cfg(window=50)
    data = synthetic_data(clips=10, seed=3, min_len=20, max_len=140)
    wins = epoch_windows(data, 50, cfg.seed, 0)
    np.testing.assert_array_equal(wins, epoch_windows(data, 50, cfg.seed, 0))       # reproducible
    assert not np.array_equal(wins, epoch_windows(data, 50, cfg.seed, 1))           # reshuffled per epoch
    assert set(wins[:, 0]) == set(np.nonzero(data.clip_split == SPLIT_TRAIN)[0])
    seeds = [mask_seed_for(cfg, 0, i) for i in range(len(wins))]
    cond, x, valid, _, _ = gather_batch(data, wins, 50, 0, seeds)
    for i, (c, s) in enumerate(wins):
        n = min(50, int(data.clip_len[c]) - s)
        assert valid[i].sum() == n and np.all(x[i, n:] == 0)                        # short clip: loss-masked pad
        m = cond[i, :n, 45:47]
        assert np.all(cond[i, :n, 33:39][m[:, 0] == 0] == 0) and np.all(cond[i, :n, 39:45][m[:, 1] == 0] == 0)
    cond2, *_ = gather_batch(data, wins, 50, 0, seeds)
    np.testing.assert_array_equal(cond, cond2)
    masked_share = float((cond[:, :, 45:47] == 0).any(axis=(1, 2)).mean())
    assert 0.0 < masked_share < 1.0 or len(wins) < 10


def test_weighted_loss_ignores_padding_and_weights_blocks():
    pred = torch.zeros(1, 3, 125)
    target = torch.zeros(1, 3, 125)
    target[0, 2] = 100.0                     # padded frame: must not count
    target[0, 0, 4] = 1.0                    # pelvis position (root weight)
    valid = torch.tensor([[1.0, 1.0, 0.0]])
    w = torch.zeros(125)
    w[4] = 2.0
    w[5] = 2.0
    total, main, vel = weighted_loss(pred, target, valid, w, 1.0)
    assert float(main) == pytest.approx((2.0 * 1.0 / 4.0) / 2.0)
    assert float(vel) == pytest.approx(2.0 * 1.0 / 4.0)   # one valid pair, diff of 1 in dim 4


def test_load_cache_reads_the_dataset_layout(tmp_path):
    d = synthetic_data(clips=4, seed=0, min_len=30, max_len=40)
    path = tmp_path / "c.npz"
    np.savez(path, cond=d.cond, x=d.x, clip_start=d.clip_start, clip_len=d.clip_len, clip_split=d.clip_split,
             joints=np.zeros((len(d.cond), 22, 3), np.float32))
    back = load_cache(str(path))
    np.testing.assert_array_equal(back.cond, d.cond)
    np.testing.assert_array_equal(back.clip_len, d.clip_len)


def test_a_mirrored_window_is_the_mirror_of_the_plain_one_masked_alike():
    from egomdm_train import mirror
    from egomdm_train.masking import apply_mask
    from egomdm_train.train import window_mask
    data = synthetic_data(clips=6, seed=4, min_len=200, max_len=220)
    wins = np.array([[0, 30], [1, 60], [2, 80]])
    seeds = [11, 12, 13]
    plain = gather_batch(data, wins, 50, 20, seeds)
    flipped = gather_batch(data, wins, 50, 20, seeds, mirrors=[True, False, True])
    for i, (c, s) in enumerate(wins):
        base = int(data.clip_start[c]) + s
        raw = data.cond[base:base + 50]
        want = plain[0][i] if i == 1 else apply_mask(mirror.mirror_cond(raw), window_mask(seeds[i], 50))
        np.testing.assert_allclose(flipped[0][i], want, atol=1e-6)   # the mask is drawn after the mirror
        want_x = plain[1][i] if i == 1 else mirror.mirror_x(plain[1][i])
        np.testing.assert_allclose(flipped[1][i], want_x, atol=1e-6)
        want_b = plain[3][i] if i == 1 else mirror.mirror_cond(data.cond[base - 20:base])
        np.testing.assert_allclose(flipped[3][i], want_b, atol=1e-6)  # burn-in mirrored, never masked


def test_training_with_geometry_and_mirror_runs_and_lowers_the_loss(tmp_path):
    data = synthetic_data(seed=2)
    cfg = _cfg(mirror=0.5, loss={"geometry": 1.0})
    before = _fixed_batch_loss(build_model(cfg, data), data, cfg)
    train(cfg, data, str(tmp_path), max_steps=40, quiet=True)
    after = _fixed_batch_loss(load_model(str(tmp_path / "last.pt")), data, cfg)
    assert after < before


def test_ema_update_is_the_closed_form_average():
    from egomdm_train.train import ema_update
    model, ema = torch.nn.Linear(2, 1), torch.nn.Linear(2, 1)
    with torch.no_grad():
        ema.weight.fill_(1.0)
        ema.bias.fill_(0.0)
        model.weight.fill_(3.0)
        model.bias.fill_(-2.0)
    ema_update(ema, model, 0.75)
    ema_update(ema, model, 0.75)
    # two steps towards a constant target: e = t + (e0 - t) * d^2
    np.testing.assert_allclose(ema.weight.detach().numpy(), 3.0 + (1.0 - 3.0) * 0.5625, rtol=1e-6)
    np.testing.assert_allclose(ema.bias.detach().numpy(), -2.0 + 2.0 * 0.5625, rtol=1e-6)


def test_a_run_with_weight_averaging_exports_the_average_and_resumes(tmp_path):
    data = synthetic_data(seed=3)
    cfg = _cfg(ema=0.9)
    train(cfg, data, str(tmp_path), max_steps=12, quiet=True)
    ck = load_checkpoint(str(tmp_path / "last.pt"))
    assert ck["ema"] is not None
    loaded = load_model(str(tmp_path / "last.pt")).state_dict()
    key = next(k for k in ck["model"] if k.endswith("weight") and ck["model"][k].dim() == 2)
    assert torch.equal(loaded[key], ck["ema"][key]) and not torch.equal(ck["ema"][key], ck["model"][key])
    train(cfg, data, str(tmp_path), max_steps=14, resume=True, quiet=True)
    ck2 = load_checkpoint(str(tmp_path / "last.pt"))
    assert ck2["step"] == 14 and not torch.equal(ck2["ema"][key], ck["ema"][key])


def test_the_baseline_config_is_the_default_recipe_without_diffusion():
    # The regression baseline is the bar the diffusion model must clear: it must differ in the mode only, and
    # train for the same number of steps.
    from egomdm_train.config import load_config, to_dict
    d = to_dict(load_config(resolve_path("Training~/configs/default.json")))
    r = to_dict(load_config(resolve_path("Training~/configs/regression.json")))
    assert d["model"]["mode"] == "diffusion" and r["model"]["mode"] == "regression"
    assert r["total_steps"] == d["total_steps"] < 200000  # both set explicitly, not the dataclass default
    for c in (d, r):
        for key in ("name",):
            del c[key]
        del c["model"]["mode"]
    assert d == r


def test_training_with_own_estimates_lowers_the_loss_and_keeps_no_graph_through_them(tmp_path):
    data = synthetic_data(seed=6)
    cfg = _cfg(own_estimate=1.0)
    model = build_model(cfg, data)
    before = _fixed_batch_loss(model, data, cfg)
    ctx = torch.zeros((2, 3, cfg.model.width), requires_grad=True)
    own = own_estimate_inputs(model, Schedule(), torch.zeros((2, 3, 125)), torch.full((2, 3), 500),
                              torch.randn((2, 3, 125)), ctx, 1.0)
    assert not own.requires_grad                           # the estimate is an input, not a path for gradients
    train(cfg, data, str(tmp_path), max_steps=40, quiet=True)
    after = _fixed_batch_loss(load_model(str(tmp_path / "last.pt")), data, cfg)
    assert after < before


def test_diffusion_only_options_leave_a_regression_run_bit_identical(tmp_path):
    # The shipped configs differ in the mode only, so the baseline trained before these options existed is the
    # baseline of a recipe that sets them: they must not touch a regression run, its RNG included.
    data = synthetic_data(seed=7)
    runs = {"off": {}, "own": {"own_estimate": 1.0}, "sampler_t": {"sampler_t": 1.0}}
    for name, over in runs.items():
        train(_cfg(model={"mode": "regression"}, **over), data, str(tmp_path / name), max_steps=6, quiet=True)
    a = load_checkpoint(str(tmp_path / "off" / "last.pt"))
    for name in ("own", "sampler_t"):
        b = load_checkpoint(str(tmp_path / name / "last.pt"))
        for k in a["model"]:
            assert torch.equal(a["model"][k], b["model"][k]), (name, k)


# Weights of two tiny 7-step runs with every training option on, recorded before train() was split into its
# steps (sum, sum of |w|, sum of w^2 over the weights, normalisation buffers aside): a refactoring that keeps
# the run bit-identical keeps them; one that reorders a random draw or an update changes them by percents.
TINY_RUNS = {
    "all": (dict(ema=0.9, mirror=0.5, speed_min=0.8, speed_max=1.25, cond_noise=0.01, own_estimate=0.5,
                 sampler_t=0.5, weight_decay=0.01, loss={"geometry": 1.0, "jerk": 0.5}),
            {"model": (63.65475352065914, 1466.3418363127748, 237.33771018267424),
             "ema": (63.614320568221956, 1466.9369973781522, 237.5236006903876)}),
    "regression": (dict(model={"mode": "regression"}, ema=0.5, loss={"geometry": 1.0}),
                   {"model": (62.97593307678471, 1472.9625738306058, 238.6918355501056),
                    "ema": (63.02739509595085, 1472.6387304890177, 238.6895578684607)}),
}


@pytest.mark.parametrize("name", sorted(TINY_RUNS))
def test_a_tiny_run_keeps_the_weights_it_had_before_the_trainer_was_split(tmp_path, name):
    over, want = TINY_RUNS[name]
    data = synthetic_data(clips=10, seed=4, min_len=40, max_len=90)
    train(_cfg(**over), data, str(tmp_path), max_steps=7, quiet=True)
    ck = load_checkpoint(str(tmp_path / "last.pt"))
    for part, (s, a, q) in want.items():
        w = np.concatenate([v.double().numpy().ravel() for k, v in ck[part].items()
                            if k not in ("cond_mean", "cond_std", "x_mean", "x_std")])
        # 1e-5: other CPUs (torch and numpy SIMD code paths) differ by 1e-7; a changed order of draws by 1e-3 and more
        np.testing.assert_allclose([w.sum(), np.abs(w).sum(), (w * w).sum()], [s, a, q], rtol=1e-5, err_msg=part)
