"""The foot plant (model.md decoding step 0; sample.plant_feet, C# FootPlanter)."""
import numpy as np

from egomdm_train import golden_plant as G
from egomdm_train import rotations as R
from egomdm_train import sample as S
from egomdm_train.golden_format import assert_matches_committed

LA, RA = S._REL_START[7], S._REL_START[8]


def _standing(n, contact_left=1.0, contact_right=0.0):
    x = np.zeros((n, S.X_DIM))
    x[:, 0], x[:, 1] = contact_left, contact_right
    x[:, 4:7] = (0.01, 0.93, 0.02)
    x[:, LA:LA + 3] = (-0.1, -0.85, 0.03)
    x[:, RA:RA + 3] = (0.1, -0.85, -0.02)
    return x


def _walking(n):
    t = np.arange(n)
    return np.stack([0.015 * t, np.zeros(n), 0.004 * t], 1), 0.3 + 0.02 * t


def _world_ankle(x, start, origin, yaw):
    return origin + R.rotate(R.yaw(yaw), x[:, 4:7] + x[:, start:start + 3])


def test_a_full_contact_foot_with_weight_one_stays_put_while_the_user_walks_and_turns():
    x = _standing(12)
    origin, yaw = _walking(12)
    out = S.plant_feet(x, origin, yaw, 1.0)
    w = _world_ankle(out, LA, origin, yaw)
    np.testing.assert_allclose(w[:, [0, 2]], np.repeat(w[:1, [0, 2]], 12, 0), atol=1e-12)
    np.testing.assert_array_equal(out[:, LA + 1], x[:, LA + 1])  # the height stays the network's
    # The right foot (contact 0) and everything but the two horizontal ankle entries are untouched.
    changed = np.any(out != x, axis=0)
    assert set(np.flatnonzero(changed)) == {LA, LA + 2}


def test_partial_weight_moves_the_ankle_that_share_of_the_way_back():
    x = _standing(2, contact_left=0.8)
    origin, yaw = _walking(2)
    out = S.plant_feet(x, origin, yaw, 0.5)
    planted = _world_ankle(out[:1], LA, origin[:1], yaw[:1])[0]
    free = _world_ankle(x[1:], LA, origin[1:], yaw[1:])[0]
    got = _world_ankle(out[1:], LA, origin[1:], yaw[1:])[0]
    expected = free + 0.4 * (planted - free)
    np.testing.assert_allclose(got[[0, 2]], expected[[0, 2]], atol=1e-12)


def test_release_distance_and_non_finite_inputs():
    x = _standing(3, 1.0, 1.0)
    origin = np.array([[0.0, 0, 0], [S.FOOT_PLANT_RELEASE + 0.1, 0, 0], [S.FOOT_PLANT_RELEASE + 0.1 + 0.05, 0, 0]])
    out = S.plant_feet(x, origin, np.zeros(3), 1.0)
    np.testing.assert_array_equal(out[1], x[1])  # jumped beyond the release: not pulled
    assert out[2, LA] == x[2, LA] - 0.05           # planted again after the jump, pulled back 5 cm
    x = _standing(3, 1.0, 1.0)
    x[1, LA + 2] = np.nan
    out = S.plant_feet(x, np.array([[0.0, 0, 0], [0.05, 0, 0], [0.1, 0, 0]]), np.zeros(3), 1.0)
    assert out[2, LA] == x[2, LA]                  # forgotten at the NaN frame: nothing to pull toward
    assert out[2, RA] != x[2, RA]


def test_decode_session_with_the_plant_off_is_decode():
    rng = np.random.default_rng(3)
    n = 20
    x = _standing(n, 1.0, 1.0) + 0.01 * rng.normal(size=(n, S.X_DIM))
    dev = np.zeros((n, 3, 7))
    dev[:, :, 6] = 1.0  # identity quaternions (x, y, z, w)
    dev[:, 0, :3] = np.stack([0.01 * np.arange(n), np.full(n, 1.6), np.zeros(n)], 1)
    from egomdm_train import body as B
    o = B.default_offsets()
    off = S.decode_session(x, dev, np.ones((n, 2)), o, S.IkSettings(foot_plant_weight=0.0))["positions"]
    np.testing.assert_array_equal(off, S.decode(x, dev, np.ones((n, 2)), o)["positions"])
    on = S.decode_session(x, dev, np.ones((n, 2)), o)["positions"]
    assert not np.array_equal(on, off)


# The inputs are float32-exact and the plant is float64 maths: where another CPU's vectorised maths rounds an
# input to the neighbouring float32, outputs move by about that float32 ulp.
FOOT_PLANT_RTOL, FOOT_PLANT_EXACT = 1e-6, ("frames", "weights", "nan_entries")


def test_golden_foot_plant_file_is_reproducible(tmp_path):
    G.write(str(tmp_path))
    fresh = assert_matches_committed(G.NAME, str(tmp_path), rtol=FOOT_PLANT_RTOL, exact=FOOT_PLANT_EXACT)
    assert np.all(np.isfinite(np.concatenate(list(fresh.values()))))
    # Every weight above 0 changes the ankles on most frames; weight 0 on none (frames with a NaN entry aside:
    # the file writes the NaN as 0).
    x = G.ankles(fresh["x0"].reshape(-1, S.X_DIM))
    clean = np.ones(len(x), bool)
    clean[fresh["nan_entries"].reshape(-1, 2)[:, 0].astype(int)] = False
    for i, w in enumerate(fresh["weights"]):
        moved = np.any(fresh[f"planted_{i}"].reshape(x.shape)[clean] != x[clean], axis=1).sum()
        assert (moved > clean.sum() // 2) if w > 0 else (moved == 0), (w, moved)


def test_golden_foot_plant_comparison_holds_with_transcendentals_one_ulp_off(tmp_path, transcendentals_one_ulp_off):
    G.write(str(tmp_path))
    assert_matches_committed(G.NAME, str(tmp_path), rtol=FOOT_PLANT_RTOL, exact=FOOT_PLANT_EXACT)
