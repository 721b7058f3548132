import json

import numpy as np
import pytest

from egomdm_train import body as B
from egomdm_train import coverage as CV
from egomdm_train import rotations as R


def _frames(rng, n):
    return rng.normal(scale=0.3, size=(n, 22, 3)) + np.array([0.0, 1.0, 0.0])


def test_descriptor_ignores_where_the_user_stands_and_faces():
    rng = np.random.default_rng(1)
    joints = _frames(rng, 50)
    turn = R.yaw(rng.uniform(-3.0, 3.0, size=50))
    moved = R.rotate(turn[:, None, :], joints) + np.array([3.0, 0.2, -7.0])
    np.testing.assert_allclose(CV.pose_descriptor(joints, 1.6), CV.pose_descriptor(moved, 1.6), atol=2e-6)


def test_descriptor_faces_forward():
    # a T-pose facing +Z (left side at -X) keeps its shoulders on the X axis, right at +X, head at the origin
    o = B.default_offsets()
    pos, _ = B.fk(o, np.zeros((1, 3)), np.tile(R.IDENTITY, (1, 22, 1)))
    for yaw in (0.0, 2.0, -2.5):
        d = CV.pose_descriptor(R.rotate(R.yaw(np.array([yaw]))[:, None, :], pos), 1.0)[0]
        right = d[CV.R_SHOULDER] - d[CV.L_SHOULDER]
        np.testing.assert_allclose(right / np.linalg.norm(right), [1.0, 0.0, 0.0], atol=1e-6)


def test_descriptor_takes_the_body_size_out():
    rng = np.random.default_rng(2)
    joints = _frames(rng, 20)
    a = CV.pose_descriptor(joints, 1.5)
    b = CV.pose_descriptor(joints * 1.3, 1.5 * 1.3)
    np.testing.assert_allclose(a, b, atol=2e-6)
    head = B.JOINT_INDEX["head"]
    assert np.all(a[:, head] == 0.0)


def test_nearest_matches_brute_force():
    rng = np.random.default_rng(3)
    pool, query = rng.normal(size=(700, 22, 3)), rng.normal(size=(300, 22, 3))
    for joints in (None, B.LOWER):
        sel = list(range(22)) if joints is None else list(joints)
        brute = np.array([np.argmin(((pool[:, sel] - q[sel]) ** 2).sum((1, 2))) for q in query])
        np.testing.assert_array_equal(CV.PoseIndex(pool, joints).nearest(query, chunk=64), brute)


def test_oracle_error_is_zero_for_training_poses_and_the_offset_otherwise():
    rng = np.random.default_rng(4)
    pool = rng.normal(size=(40, 22, 3)).astype(np.float32)
    assert np.all(CV.PoseIndex(pool).errors(pool[:10]) == 0.0)
    query = pool[:5].copy()
    query[:, 7] += np.array([0.03, 0.0, 0.04], dtype=np.float32)   # far smaller than the pool's spacing
    err = CV.PoseIndex(pool).errors(query)
    np.testing.assert_allclose(err[:, 7], 0.05, atol=1e-6)
    assert np.all(np.delete(err, 7, axis=1) == 0.0)


def test_legs_chosen_on_their_own_fit_at_least_as_well():
    rng = np.random.default_rng(5)
    pool, query = rng.normal(size=(500, 22, 3)), rng.normal(size=(100, 22, 3))
    low = list(B.LOWER)
    whole = CV.PoseIndex(pool).errors(query)[:, low]
    legs = CV.PoseIndex(pool, B.LOWER).errors(query)[:, low]
    sq = lambda e: (e ** 2).sum(1)
    assert np.all(sq(legs) <= sq(whole) + 1e-9)
    assert sq(legs).mean() < sq(whole).mean()


def _cache(rng):
    """Two train clips and two held-out ones: a copy of a train clip, and that clip with the legs spread."""
    joints = _frames(rng, 32)
    spread = joints.copy()
    spread[:, list(B.LOWER), 0] += 0.2   # 0.2 m sideways on a 2 m body: 0.1 in descriptor units
    clips = [(joints, 0, "walk"), (_frames(rng, 32), 0, "walk"), (joints, 1, "copy"), (spread, 1, "kick")]
    data = {k: [] for k in ("joints", "clip_start", "clip_len", "clip_split", "clip_style", "clip_height")}
    start = 0
    for j, split, style in clips:
        data["joints"].append(j)
        data["clip_start"].append(start)
        data["clip_len"].append(len(j))
        data["clip_split"].append(split)
        data["clip_style"].append(style)
        data["clip_height"].append(2.0)
        start += len(j)
    data["joints"] = np.concatenate(data["joints"])
    return {k: np.asarray(v) for k, v in data.items()}


def test_coverage_reports_each_style_in_centimetres():
    rows = CV.coverage(_cache(np.random.default_rng(6)), "heldout", pool_stride=1, query_stride=2)
    assert rows["copy"]["frames"] == 16 and rows["all"]["frames"] == 32
    assert rows["copy"]["MPJPE"] == pytest.approx(0.0, abs=1e-4)
    # the spread legs' nearest leg pose is their own unspread one, 20 cm off on each of the 8 leg joints
    assert rows["kick"]["LPE_legs_only"] == pytest.approx(20.0, abs=1e-3)
    assert rows["kick"]["LPE"] == pytest.approx(20.0, abs=1e-3)
    assert rows["all"]["LPE"] == pytest.approx(10.0, abs=1e-3)
    table = CV.format_table(rows)
    assert table.splitlines()[-1].startswith("| all | 32 |")


def test_command_prints_the_table_and_refuses_what_it_cannot_read(tmp_path, capsys):
    path = tmp_path / "cache.npz"
    np.savez(path, **_cache(np.random.default_rng(7)))
    out = tmp_path / "cov.json"
    CV.main(["--data", str(path), "--query-stride", "4", "--json", str(out)])
    assert "| copy | 8 | 0.00 |" in capsys.readouterr().out
    assert json.loads(out.read_text())["styles"]["kick"]["LPE_legs_only"] == pytest.approx(20.0, abs=1e-3)
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    for bad, message in (("none.npz", "not found"), ("other.npz", "not a dataset cache")):
        with pytest.raises(SystemExit):
            CV.main(["--data", str(tmp_path / bad)])
        assert message in capsys.readouterr().err
    only_heldout = dict(_cache(np.random.default_rng(8)))
    only_heldout["clip_split"] = np.ones_like(only_heldout["clip_split"])
    np.savez(tmp_path / "heldout.npz", **only_heldout)
    with pytest.raises(SystemExit):
        CV.main(["--data", str(tmp_path / "heldout.npz")])
    assert "no training clips" in capsys.readouterr().err
