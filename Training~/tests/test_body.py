import numpy as np

from egomdm_train import body as B
from egomdm_train import rotations as R


def test_tables_consistent():
    assert len(B.JOINT_NAMES) == 22 and B.PARENTS[0] == -1
    assert all(B.PARENTS[j] < j for j in range(1, 22))
    for j, c in enumerate(B.MAIN_CHILD):
        if c >= 0:
            assert B.PARENTS[c] == j
    assert sorted(B.UPPER + B.LOWER) == list(range(22))
    for a, b, c in B.LIMBS:
        assert B.PARENTS[c] == b and B.PARENTS[b] == a


def test_default_offsets_follow_rest_directions():
    o = B.default_offsets()
    for j in range(1, 22):
        d = B.rest_direction_of_child(j)
        if d is not None:
            assert np.allclose(o[j] / np.linalg.norm(o[j]), d)


def test_fk_against_hand_computed_chain():
    o = B.default_offsets()
    q = R.identity((1, 22))
    q[0, 1] = R.from_axis_angle([1, 0, 0], np.pi / 2)  # L_hip: leg swings so the thigh points along +Z
    q[0, 4] = R.from_axis_angle([1, 0, 0], -np.pi / 2)  # knee bends back down
    pos, glob = B.fk(o, np.array([[0.0, 1.0, 0.0]]), q)
    hip = np.array([0, 1, 0]) + o[1]
    assert np.allclose(pos[0, 1], hip)
    # Unity's quaternion formula: +90 deg about X takes -Y to -Z.
    knee = hip + np.array([0, 0, -0.43])
    assert np.allclose(pos[0, 4], knee)
    assert np.allclose(pos[0, 7], knee + np.array([0, -0.42, 0]))
    assert np.allclose(glob[0, 7], [0, 0, 0, 1])


def test_fk_keeps_bone_lengths():
    o = B.default_offsets()
    q = R.normalize(np.random.default_rng(1).normal(size=(5, 22, 4)))
    pos, _ = B.fk(o, np.zeros((5, 3)), q)
    for j in range(1, 22):
        d = np.linalg.norm(pos[:, j] - pos[:, B.PARENTS[j]], axis=-1)
        assert np.allclose(d, np.linalg.norm(o[j]))


def test_height_and_features():
    o = B.default_offsets()
    # head above pelvis 0.12+0.14+0.06+0.22+0.10, feet below 0.08+0.43+0.42, plus 0.10
    assert abs(B.height(o) - (0.64 + 0.93 + 0.10)) < 1e-12
    f = B.body_features(o)
    assert f.shape == (22,) and f[0] == B.height(o)
    assert np.allclose(f[1:], np.linalg.norm(o[1:], axis=-1))
