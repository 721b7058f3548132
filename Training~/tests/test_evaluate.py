import json

import numpy as np
import pytest

from egomdm_train import body as B
from egomdm_train import evaluate as E
from egomdm_train import rotations as R
from egomdm_train import sample as S
from egomdm_train import devices, signals


def _clip(rng, n, scale):
    o = B.default_offsets() * scale
    t = np.arange(n)[:, None, None] / 60.0
    w = rng.normal(scale=0.3, size=(1, 22, 3))
    q = R.from_rotvec(0.3 * np.sin(2.0 * t + w) + 0.2 * w)
    q[:, [10, 11]] = R.IDENTITY
    q[:, [4, 5]] = R.from_axis_angle([1, 0, 0], -0.6)[None, None]   # knees and elbows bent, off the
    q[:, 18] = R.from_axis_angle([0, 1, 0], -0.8)[None]               # straight-limb reach cap
    q[:, 19] = R.from_axis_angle([0, 1, 0], 0.8)[None]
    root = np.stack([0.3 * t[:, 0, 0], np.full(n, 0.93 * scale), 0.1 * np.sin(t[:, 0, 0])], axis=-1)
    pos, glob = B.fk(o, root, q)
    dev = devices.synthesize(pos, glob, o)
    cond = signals.compute_cond(dev, B.body_features(o))
    x = S.encode(q, root, o, dev, S.contacts_from_positions(pos))
    return dict(cond=cond, x=x, joints=pos, devices=dev, body=o)


@pytest.fixture(scope="module")
def data():
    rng = np.random.default_rng(0)
    clips = [_clip(rng, n, s) for n, s in ((50, 1.0), (70, 0.9), (40, 1.1))]
    d = {k: np.concatenate([c[k] for c in clips]).astype(np.float32) for k in ("cond", "x", "joints", "devices")}
    d["clip_len"] = np.array([len(c["x"]) for c in clips])
    d["clip_start"] = np.concatenate([[0], np.cumsum(d["clip_len"])[:-1]])
    d["clip_split"] = np.array([1, 0, 1])
    d["clip_body"] = np.stack([c["body"] for c in clips]).astype(np.float32)
    return d


class OracleModel:
    """Returns the ground-truth x of the clip whose unmasked 'rest' block matches the condition."""
    mode = "diffusion"

    def __init__(self, data, noise=0.0):
        self.table = {}
        for s, n in zip(data["clip_start"], data["clip_len"]):
            self.table[data["cond"][s:s + n, :33].tobytes()] = data["x"][s:s + n]
        self.noise = noise
        self.calls = []


def oracle_predict(model, cond, steps, seed):
    model.calls.append((len(cond), steps, seed))
    x = model.table[np.asarray(cond[:, :33], dtype=np.float32).tobytes()].astype(np.float64)
    if model.noise:
        x = x + np.random.default_rng(seed + (steps or 0)).normal(scale=model.noise, size=x.shape)
    return x


def test_oracle_model_scores_zero_error(data):
    model = OracleModel(data)
    # The foot plant off and the legs' hard reach: the truth must come back exactly through prediction,
    # decoding and metrics.
    rep = E.run([("oracle", model)], data, "heldout", [2, 5], "none", predict=oracle_predict,
                ik_settings=E.decode_settings(foot_plant=0.0, leg_softness=0.0))
    assert rep["clips"] == 2 and rep["frames"] == 90 and rep["foot_plant_weight"] == 0.0
    assert rep["leg_softness"] == [0.0, 0.0]
    assert [r["steps"] for r in rep["rows"]] == [-1, 2, 5]
    assert rep["rows"][0]["model"] == "ground-truth" and rep["rows"][0]["metrics"]["MPJPE"] == 0
    assert rep["rows"][0]["metrics"]["Jitter"] > 0
    for r in rep["rows"][1:]:
        m = r["metrics"]
        assert m["MPJPE"] < 1e-3 and m["HPE"] < 1e-3 and m["MPJVE"] < 0.1  # float32 cache: ~1e-5 m
    assert "| oracle | 5 |" in rep["table"]
    assert sorted(c[1] for c in model.calls) == [2, 2, 5, 5]
    # With the default plant the truth's contact feet (which move under 1 cm a frame) lag a little, no more.
    planted = E.run([("oracle", model)], data, "heldout", [5], "none", predict=oracle_predict)
    assert planted["foot_plant_weight"] == S.FOOT_PLANT_DEFAULT_WEIGHT
    assert planted["leg_softness"] == [S.LEG_SOFTNESS, S.LEG_SOFTNESS]
    assert 0.0 < planted["rows"][1]["metrics"]["MPJPE"] < 0.1


def test_masking_seed_reports_masked_hand_error_and_noisy_model_scores_worse(data):
    model = OracleModel(data, noise=0.02)
    rep = E.run([("noisy", model)], data, "heldout", [5], "seed", seed=3, predict=oracle_predict)
    m = rep["rows"][1]["metrics"]
    assert m["MPJPE"] > 0.5
    assert "HPE (masked)" in rep["table"]
    # the masks come from the contract's generator with the per-clip seed
    mask = E.clip_mask(50, "seed", 3 + 0)
    assert mask.shape == (50, 2) and set(np.unique(mask)) <= {0.0, 1.0}


def test_regression_model_gives_one_row(data):
    model = OracleModel(data)
    model.mode = "regression"
    rep = E.run([("reg", model)], data, "heldout", [2, 5, 10], "none", predict=oracle_predict)
    assert [r["steps"] for r in rep["rows"]] == [-1, 0]
    assert "| reg | reg |" in rep["table"]
    assert all(c[1] is None for c in model.calls)


def test_diversity_of_a_deterministic_model_is_zero(data):
    model = OracleModel(data)
    rep = E.run([("o", model)], data, "heldout", [5], "none", predict=oracle_predict, diversity_samples=3,
                max_clips=1)
    assert rep["rows"][1]["metrics"]["Diversity"] == pytest.approx(0.0, abs=1e-9)


def _untrained_checkpoint_and_cache(data, tmp_path, seed):
    """A tiny untrained diffusion checkpoint and the fixture's clips as a dataset cache, for the CLI."""
    torch = pytest.importorskip("torch")
    from egomdm_train.config import TrainConfig, to_dict
    from egomdm_train.model import EgoMDM
    cfg = TrainConfig()
    cfg.model.hidden, cfg.model.width, cfg.model.blocks = 16, 16, 1
    torch.manual_seed(seed)
    ckpt = tmp_path / "tiny.pt"
    torch.save({"config": to_dict(cfg), "model": EgoMDM(cfg.model).state_dict()}, str(ckpt))
    cache = tmp_path / "cache.npz"
    np.savez(str(cache), meta_json=np.array(json.dumps({"test": True})), **data)
    return ckpt, cache


def test_cli_runs_a_real_untrained_checkpoint(data, tmp_path, capsys):
    ckpt, cache = _untrained_checkpoint_and_cache(data, tmp_path, 0)
    out = tmp_path / "r.json"
    assert E.main(["--model", str(ckpt), "--data", str(cache), "--steps", "1", "2", "--masking", "seed",
                   "--max-clips", "1", "--json", str(out)]) == 0
    rep = json.loads(out.read_text())
    assert [r["steps"] for r in rep["rows"]] == [-1, 1, 2] and rep["clips"] == 1
    assert np.isfinite(rep["rows"][1]["metrics"]["MPJPE"])
    assert "| tiny.pt | 2 |" in capsys.readouterr().out


def test_cli_calls_scores_the_estimate_after_that_many_denoiser_calls(data, tmp_path):
    ckpt, cache = _untrained_checkpoint_and_cache(data, tmp_path, 1)

    def mpjpe(*args):
        out = tmp_path / "r.json"
        assert E.main(["--model", str(ckpt), "--data", str(cache), "--max-clips", "1", "--json", str(out),
                       *args]) == 0
        rep = json.loads(out.read_text())
        return rep["calls"], rep["rows"][1]["metrics"]["MPJPE"]

    # Every K starts with one call at tau = 999 on the same noise, so the first call of K = 5 is all of K = 1.
    assert mpjpe("--steps", "5", "--calls", "1") == (1, mpjpe("--steps", "1")[1])
    assert mpjpe("--steps", "5", "--calls", "5") == (5, mpjpe("--steps", "5")[1])
    assert mpjpe("--steps", "5", "--calls", "2")[1] != mpjpe("--steps", "5")[1]
    with pytest.raises(SystemExit):
        E.main(["--model", str(ckpt), "--data", str(cache), "--steps", "2", "5", "--calls", "3"])


def test_max_clips_spreads_over_the_split():
    d = {"clip_split": np.array([1] * 10 + [0] * 3 + [1] * 10)}
    assert E.clip_indices(d, "heldout", 3) == [0, 13, 22]
    assert E.clip_indices(d, "train") == [10, 11, 12]
    assert len(E.clip_indices(d, "heldout", 50)) == 20


def test_by_style_splits_the_error_and_removes_each_clips_offset(data):
    d = dict(data)
    d["clip_style"] = np.array(["slow", "train-style", "fast"])
    model = OracleModel(d)

    def shifted(m, cond, steps, seed):
        # 3 cm on the canonical pelvis position of one clip: the head anchor keeps the torso on the HMD, so
        # the legs' targets carry the offset, nearly the same in the heading frame on every frame (the IK
        # varies it a little with the pose).
        x = oracle_predict(m, cond, steps, seed)
        if len(x) == 40:
            x[:, S.PELVIS_POS.start] += 0.03
        return x
    rep = E.run([("o", model)], d, "heldout", [5], "none", predict=shifted, by_style=True,
                ik_settings=S.IkSettings(foot_plant_weight=0.0))  # exact truth for the unshifted style
    rows = {r["style"]: r["metrics"] for r in rep["style_rows"]}
    assert sorted(rows) == ["all", "fast", "slow"]
    assert (rows["slow"]["frames"], rows["fast"]["frames"], rows["all"]["frames"]) == (50, 40, 90)
    assert rows["slow"]["MPJPE"] < 1e-3
    assert rows["fast"]["LPE"] > 1.5 and rows["fast"]["LPE_offset_free"] < 0.25 * rows["fast"]["LPE"]
    assert rows["fast"]["MPJPE_offset_free"] < 0.25 * rows["fast"]["MPJPE"]
    main = rep["rows"][1]["metrics"]
    assert rows["all"]["MPJPE"] == pytest.approx(main["MPJPE"]) and rows["all"]["LPE"] == pytest.approx(main["LPE"])
    assert "| o | 5 | fast | 40 |" in rep["style_table"]
    assert "style_rows" not in E.run([("o", model)], d, "heldout", [5], "none", predict=oracle_predict)


def test_by_height_groups_clips_by_the_body_they_were_scaled_to(data):
    d = dict(data)
    d["clip_variant"] = np.array([0, 0, 1])
    d["clip_height"] = np.array([1.75, 1.75, 1.2], dtype=np.float32)
    model = OracleModel(d)

    def shifted(m, cond, steps, seed):  # an error on the scaled clip only (40 frames)
        x = oracle_predict(m, cond, steps, seed)
        if len(x) == 40:
            x[:, S.PELVIS_POS.start] += 0.03
        return x
    rep = E.run([("o", model)], d, "heldout", [5], "none", predict=shifted, by_height=True,
                ik_settings=S.IkSettings(foot_plant_weight=0.0))
    rows = {r["style"]: r["metrics"] for r in rep["style_rows"]}
    assert sorted(rows) == ["1.20 m", "all", "original"]
    assert (rows["original"]["frames"], rows["1.20 m"]["frames"]) == (50, 40)
    assert rows["original"]["MPJPE"] < 1e-3 and rows["1.20 m"]["LPE"] > 1.5
    assert rep["style_table"].startswith("| Model | K | body |") and "| o | 5 | 1.20 m | 40 |" in rep["style_table"]
    assert [E.body_group(d, c) for c in range(3)] == ["original", "original", "1.20 m"]
    with pytest.raises(ValueError):
        E.run([("o", model)], d, "heldout", [5], "none", predict=shifted, by_height=True, by_style=True)


def test_the_arrays_evaluation_loads_include_what_grouping_by_body_reads(data, tmp_path):
    d = dict(data)
    d["clip_variant"] = np.array([0, 0, 1])
    d["clip_height"] = np.array([1.75, 1.75, 1.2], dtype=np.float32)
    d["x"] = data["x"]  # the cache's big arrays stay on disk
    path = str(tmp_path / "cache.npz")
    np.savez(path, **d)
    loaded = E.load_eval_arrays(path)
    assert "x" not in loaded
    assert [E.body_group(loaded, c) for c in range(3)] == ["original", "original", "1.20 m"]
    del loaded["clip_height"]
    with pytest.raises(ValueError, match="clip_height"):
        E.body_group(loaded, 2)


def test_per_joint_reports_each_joints_error_beside_the_totals(data):
    model = OracleModel(data)
    rep = E.run([("o", model)], data, "heldout", [5], "none", predict=oracle_predict, per_joint=True)
    (row,) = rep["joint_rows"]
    main = rep["rows"][1]["metrics"]
    assert row["model"] == "o" and row["steps"] == 5 and len(row["PE"]) == len(row["Jitter"]) == 22
    assert np.mean(row["PE"]) == pytest.approx(main["MPJPE"]) and np.mean(row["Jitter"]) == pytest.approx(main["Jitter"])
    assert rep["joint_table"].splitlines()[0] == "| joint | o K=5 PE | o K=5 Jitter |"
    assert rep["joint_table"].splitlines()[2].startswith("| Hips | ")
    assert "joint_rows" not in E.run([("o", model)], data, "heldout", [5], "none", predict=oracle_predict)


def test_leg_softness_reaches_the_decoder_and_only_the_legs(data):
    # The largest softness eases every leg whose ankle is within half its length of full reach: the legs'
    # error appears, the arms' and the hands' stay as the hard reach leaves them.
    model = OracleModel(data)
    hard = E.run([("oracle", model)], data, "heldout", [5], "none", predict=oracle_predict,
                 ik_settings=E.decode_settings(foot_plant=0.0, leg_softness=0.0))["rows"][1]["metrics"]
    soft = E.run([("oracle", model)], data, "heldout", [5], "none", predict=oracle_predict,
                 ik_settings=E.decode_settings(foot_plant=0.0, leg_softness=S.MAX_SOFTNESS))["rows"][1]["metrics"]
    assert soft["LPE"] > hard["LPE"] + 0.5
    assert abs(soft["HPE"] - hard["HPE"]) < 1e-9 and abs(soft["UPE"] - hard["UPE"]) < 1e-9


def test_the_output_filter_option_smooths_a_noisy_model_and_is_reported(data):
    noisy = OracleModel(data, noise=0.02)
    off = E.run([("noisy", noisy)], data, "heldout", [5], "none", predict=oracle_predict)
    on = E.run([("noisy", noisy)], data, "heldout", [5], "none", predict=oracle_predict,
               ik_settings=E.decode_settings(output_filter=S.OutputFilter(True, 2.0, 1.0)))
    assert off["output_filter"] == "off" and on["output_filter"] == "2,1,1"
    assert on["rows"][1]["metrics"]["Jitter"] < 0.5 * off["rows"][1]["metrics"]["Jitter"]
    for k in ("Jitter", "Skate", "Ground"):  # the ground truth's own row does not depend on the decoding
        assert on["rows"][0]["metrics"][k] == off["rows"][0]["metrics"][k]
    # The hands still meet the controllers (here better: the noise on the wrist-in-controller offset is smoothed).
    assert on["rows"][1]["metrics"]["HPE"] <= off["rows"][1]["metrics"]["HPE"] + 0.1
