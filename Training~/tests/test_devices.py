import numpy as np

from egomdm_train import body, devices
from egomdm_train import rotations as R


def _pose(n=6, seed=0):
    rs = np.random.default_rng(seed)
    offsets = body.default_offsets()
    local = R.from_rotvec(rs.normal(0, 0.4, (n, 22, 3)))
    root = rs.normal(0, 0.2, (n, 3)) + [0.0, 1.0, 0.0]
    pos, glob = body.fk(offsets, root, local)
    return offsets, pos, glob


def test_offsets_in_joint_frames_scale_with_height():
    offsets, pos, glob = _pose()
    for scale in (1.0, 1.3):
        o = offsets * scale
        pos_s = pos * scale
        d = devices.synthesize(pos_s, glob, o)
        s = body.height(o) / devices.NOMINAL_HEIGHT
        eye = R.rotate(R.conj(glob[:, 15]), d[:, 0, :3] - pos_s[:, 15])
        np.testing.assert_allclose(eye, np.tile(devices.EYE_OFFSET * s, (6, 1)), atol=1e-12)
        left = R.rotate(R.conj(glob[:, 20]), d[:, 1, :3] - pos_s[:, 20])
        right = R.rotate(R.conj(glob[:, 21]), d[:, 2, :3] - pos_s[:, 21])
        np.testing.assert_allclose(left, np.tile([-0.08 * s, -0.03 * s, 0.0], (6, 1)), atol=1e-12)
        np.testing.assert_allclose(right, np.tile([0.08 * s, -0.03 * s, 0.0], (6, 1)), atol=1e-12)
        np.testing.assert_allclose(np.abs(R.dot(d[:, 1, 3:], glob[:, 20])), 1.0, atol=1e-12)
        np.testing.assert_allclose(np.abs(R.dot(d[:, 0, 3:], glob[:, 15])), 1.0, atol=1e-12)


def test_rest_pose_hmd_is_in_front_of_and_above_the_head():
    offsets = body.default_offsets()
    pos, glob = body.fk(offsets, np.array([[0.0, 1.0, 0.0]]), R.identity((1, 22)))
    d = devices.synthesize(pos, glob, offsets)
    rel = d[0, 0, :3] - pos[0, 15]
    assert rel[2] > 0.05 and rel[1] > 0.05 and abs(rel[0]) < 1e-12
    assert d[0, 1, 0] < pos[0, 20, 0] and d[0, 2, 0] > pos[0, 21, 0]  # grips beyond the wrists (T-pose)


def test_noise_has_the_requested_spread_and_leaves_rotations():
    offsets, pos, glob = _pose(n=4000, seed=1)
    clean = devices.synthesize(pos, glob, offsets)
    noisy = devices.synthesize(pos, glob, offsets, noise_std=0.01, rng=np.random.default_rng(5))
    diff = noisy[..., :3] - clean[..., :3]
    assert abs(diff.std() - 0.01) < 0.0005
    np.testing.assert_array_equal(noisy[..., 3:], clean[..., 3:])
