import json
import os
import subprocess
import sys

import numpy as np
import pytest

from egomdm_train import body, dataset, masking, sample, signals
from egomdm_train.rng import Pcg32

DATA = dataset.DEFAULT_DATA_ROOT
WANTED = ("dataset-2_wave-left-hand_normal_001", "dataset-2_walk_youthful_001", "martial/07")


@pytest.fixture(scope="module")
def tiny_cache(tmp_path_factory):
    if not os.path.isdir(DATA):
        pytest.skip("mocap not unpacked")
    clips = [c for c in dataset.discover(DATA) if c.name in WANTED]
    assert len(clips) == 3
    out = str(tmp_path_factory.mktemp("cache") / "tiny.npz")
    info = dataset.build(out, variants=2, data_root=DATA, clips=clips, log=lambda *a, **k: None)
    return out, info


def test_arrays_shapes_and_index(tiny_cache):
    out, info = tiny_cache
    assert not os.path.exists(out + ".tmp.npz")
    d = dataset.load(out)
    n = d["cond"].shape[0]
    assert d["x"].shape == (n, 125) and d["cond"].shape == (n, 69) and d["joints"].shape == (n, 22, 3)
    assert d["local_rot"].shape == (n, 22, 4) and d["root"].shape == (n, 3) and d["devices"].shape == (n, 3, 7)
    for k in ("cond", "x", "joints", "local_rot", "root", "devices"):
        assert d[k].dtype == np.float32 and np.all(np.isfinite(d[k])), k
    starts, lens = d["clip_start"], d["clip_len"]
    assert starts[0] == 0 and np.all(starts[1:] == starts[:-1] + lens[:-1]) and starts[-1] + lens[-1] == n
    m = len(starts)
    for k in ("clip_split", "clip_name", "clip_dataset", "clip_style", "clip_variant"):
        assert d[k].shape == (m,), k
    assert d["clip_body"].shape == (m, 22, 3)
    # train clip: original + 2 variants; held-out (youthful, martial): original only
    names = list(d["clip_name"])
    assert names.count("dataset-2_wave-left-hand_normal_001") == 3
    assert names.count("dataset-2_walk_youthful_001") == 1
    assert sum(1 for s in names if s.startswith("martial/07")) >= 1
    split = dict(zip(names, d["clip_split"]))
    assert split["dataset-2_walk_youthful_001"] == dataset.SPLIT_HELDOUT
    assert split["dataset-2_wave-left-hand_normal_001"] in (dataset.SPLIT_TRAIN, dataset.SPLIT_RANDOM_VAL)
    assert all(split[s] == dataset.SPLIT_HELDOUT for s in names if s.startswith("martial/"))
    meta = d["meta"]
    assert "CC BY-NC 4.0" in meta["sources"]["bandai"]["licence"] and "mocap.cs.cmu.edu" in meta["sources"]["cmu"]["licence"]
    assert meta["fps"] == 60.0 and meta["frames"] == n


def test_entries_are_consistent_with_the_modules(tiny_cache):
    out, _ = tiny_cache
    d = dataset.load(out)
    for e in range(len(d["clip_start"])):
        s, l = d["clip_start"][e], d["clip_len"][e]
        offsets = d["clip_body"][e].astype(np.float64)
        lr, root = d["local_rot"][s:s + l].astype(np.float64), d["root"][s:s + l].astype(np.float64)
        pos, _ = body.fk(offsets, root, lr)
        assert np.abs(pos - d["joints"][s:s + l]).max() < 1e-4
        assert abs(pos[..., 1].min()) < 1e-4  # floor at 0
        cond = signals.compute_cond(d["devices"][s:s + l], body.body_features(offsets))
        np.testing.assert_allclose(cond, d["cond"][s:s + l], atol=2e-3)
        np.testing.assert_allclose(d["cond"][s:s + l, 45:47], 1.0)
        x = sample.encode(lr, root, offsets, d["devices"][s:s + l], sample.contacts_from_positions(pos))
        np.testing.assert_allclose(x[:, 4:], d["x"][s:s + l, 4:], atol=2e-3)
        assert abs(d["clip_height"][e] - body.height(offsets)) < 1e-4
    heights = d["clip_height"][d["clip_variant"] > 0]
    assert np.all((heights >= 1.05 - 1e-4) & (heights <= 1.95 + 1e-4))


def test_masking_a_cached_clip():
    cond = np.ones((200, 69), dtype=np.float32)
    left, right = masking.mask_sequence(Pcg32(1), 200)
    masked = masking.apply_mask(cond, np.stack([left, right], axis=1))
    np.testing.assert_array_equal(masked[:, 45], left)
    assert np.all(masked[left == 0, 33:39] == 0)


def test_split_assignment_is_stable_and_about_five_percent():
    clips = [dataset.ClipSource("bandai", "", f"dataset-2_walk_normal_{i:03d}", "normal", "walk") for i in range(2000)]
    a = dataset.assign_splits(clips, seed=0)
    b = dataset.assign_splits(clips[::-1], seed=0)[::-1]
    np.testing.assert_array_equal(a, b)
    frac = np.mean(a == dataset.SPLIT_RANDOM_VAL)
    assert 0.035 < frac < 0.065


def test_train_heldout_moves_the_heldout_styles_into_training_and_keeps_random_val():
    styles = [("bandai", "normal"), ("bandai", "elderly"), ("bandai", "youthful"), ("cmu", "martial"), ("cmu", "salsa")]
    clips = [dataset.ClipSource(ds, "", f"{st}_{i:03d}", st, "walk") for i in range(400) for ds, st in styles]
    clips.append(dataset.ClipSource("amass", "", "HumanEva/S1/walk", "HumanEva", "S1", heldout=True))
    held = np.array([c.style in ("elderly", "youthful", "martial") or c.heldout for c in clips])
    validation = dataset.assign_splits(clips, seed=0)
    release = dataset.assign_splits(clips, seed=0, train_heldout=True)
    np.testing.assert_array_equal(validation[held], dataset.SPLIT_HELDOUT)
    np.testing.assert_array_equal(release[held], dataset.SPLIT_TRAIN)
    np.testing.assert_array_equal(release[~held], validation[~held])  # the same random-val clips
    assert np.sum(release == dataset.SPLIT_RANDOM_VAL) > 0 and not np.any(release == dataset.SPLIT_HELDOUT)


def test_release_cache_gives_heldout_clips_body_variants_and_marks_them(tmp_path):
    if not os.path.isdir(DATA):
        pytest.skip("mocap not unpacked")
    clips = [c for c in dataset.discover(DATA) if c.name in WANTED[:2]]  # one train clip, one held-out clip
    out = str(tmp_path / "release.npz")
    dataset.build(out, variants=2, data_root=DATA, clips=clips, log=lambda *a, **k: None, train_heldout=True)
    d = dataset.load(out)
    assert d["meta"]["train_heldout"] is True
    assert np.all(d["clip_split"] == dataset.SPLIT_TRAIN)
    youthful = d["clip_name"] == "dataset-2_walk_youthful_001"
    assert sorted(d["clip_variant"][youthful]) == [0, 1, 2]
    np.testing.assert_array_equal(d["clip_heldout_style"], youthful)
    assert len(set(np.round(d["clip_height"][youthful], 3))) == 3  # new bodies, not copies
    with pytest.raises(SystemExit, match="heldout-heights"):
        dataset.build(out, data_root=DATA, clips=clips, train_heldout=True, heldout_heights=(1.5,),
                      log=lambda *a, **k: None)


def test_cli_smoke(tmp_path):
    if not os.path.isdir(DATA):
        pytest.skip("mocap not unpacked")
    out = tmp_path / "cli.npz"
    root = os.path.join(os.path.dirname(__file__), "..")
    r = subprocess.run([sys.executable, "-m", "egomdm_train.dataset", "build", "--out", str(out), "--variants", "0",
                        "--limit", "2"], cwd=root, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert "train" in r.stdout and out.exists()


def test_heldout_heights_put_the_same_motion_on_scaled_bodies(tmp_path):
    if not os.path.isdir(DATA):
        pytest.skip("mocap not unpacked")
    clips = [c for c in dataset.discover(DATA) if c.name in WANTED[:2]]  # one train clip, one held-out clip
    out = str(tmp_path / "bodies.npz")
    dataset.build(out, variants=2, data_root=DATA, clips=clips, log=lambda *a, **k: None,
                  heldout_heights=(1.2, 1.9), only_split=dataset.SPLIT_HELDOUT)
    d = dataset.load(out)
    assert list(d["clip_name"]) == ["dataset-2_walk_youthful_001"] * 3  # the train clip is left out
    assert list(d["clip_variant"]) == [0, 1, 2] and np.all(d["clip_split"] == dataset.SPLIT_HELDOUT)
    np.testing.assert_allclose(d["clip_height"][1:], [1.2, 1.9], atol=1e-5)
    assert d["meta"]["heldout_heights"] == [1.2, 1.9] and d["meta"]["only_split"] == dataset.SPLIT_HELDOUT
    assert d["meta"]["clips"] == 1
    s, n = d["clip_start"], d["clip_len"]
    joints0 = d["joints"][s[0]:s[0] + n[0]].astype(np.float64)
    for v in (1, 2):
        k = body.height(d["clip_body"][v].astype(np.float64)) / body.height(d["clip_body"][0].astype(np.float64))
        k_span = (d["clip_height"][v] - body.HEIGHT_MARGIN) / (d["clip_height"][0] - body.HEIGHT_MARGIN)
        assert k == pytest.approx(float(d["clip_height"][v] / d["clip_height"][0]), rel=1e-5)
        # proportions kept: every bone is scaled alike, the rotations are the original's, and with the floor
        # re-levelled the whole motion is the original scaled about the floor origin (closed form)
        np.testing.assert_allclose(d["clip_body"][v], k_span * d["clip_body"][0], atol=1e-5)
        np.testing.assert_array_equal(d["local_rot"][s[v]:s[v] + n[v]], d["local_rot"][s[0]:s[0] + n[0]])
        np.testing.assert_allclose(d["joints"][s[v]:s[v] + n[v]], k_span * joints0, atol=2e-4)
    with pytest.raises(ValueError, match="human height"):
        dataset.build(out, data_root=DATA, clips=clips, heldout_heights=(0.05,), log=lambda *a, **k: None)
