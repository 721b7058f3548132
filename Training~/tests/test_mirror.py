import numpy as np

from egomdm_train import body, dataset, mirror, retarget
from egomdm_train import rotations as R

from test_sample import _pose


def _motion(seed, frames=90, asymmetric=True):
    rng = np.random.default_rng(seed)
    o = body.default_offsets()
    if asymmetric:  # the permutation must hold for any body, with the body mirrored too
        o = o * rng.uniform(0.9, 1.1, size=(22, 1))
    # smooth random motion: interpolate a few random key poses, walk the root
    keys = _pose(rng, 4)
    t = np.linspace(0, 3, frames)
    i = np.minimum(t.astype(int), 2)
    local = R.slerp(keys[i], keys[i + 1], (t - i)[:, None])
    root = np.cumsum(rng.normal(0, 0.01, (frames, 3)), axis=0) + [0.0, 0.95, 0.0]
    return retarget.Motion(o, local, root, 60.0)


def _mirrored_in_pose_space(m):
    """The reference: mirror the skeleton and the motion themselves (x -> -x, quaternion (x, -y, -z, w),
    left and right joints trading places), written independently of mirror.py's block tables."""
    twin = list(range(22))
    for a, b in ((1, 2), (4, 5), (7, 8), (10, 11), (13, 14), (16, 17), (18, 19), (20, 21)):
        twin[a], twin[b] = b, a
    o = m.offsets[twin] * [-1.0, 1.0, 1.0]
    q = m.local_rot[:, twin] * [1.0, -1.0, -1.0, 1.0]
    return retarget.Motion(o, q, m.root * [-1.0, 1.0, 1.0], m.fps)


def test_mirrored_arrays_equal_the_arrays_of_the_mirrored_motion():
    for seed in (0, 1):
        m = _motion(seed)
        a = dataset.clip_arrays(m)
        b = dataset.clip_arrays(_mirrored_in_pose_space(m))
        np.testing.assert_allclose(mirror.mirror_cond(a["cond"]), b["cond"], atol=2e-5)
        np.testing.assert_allclose(mirror.mirror_x(a["x"]), b["x"], atol=2e-5)
        np.testing.assert_allclose(mirror.mirror_offsets(m.offsets), _mirrored_in_pose_space(m).offsets)


def test_mirroring_twice_is_the_identity_and_changes_a_walk():
    a = dataset.clip_arrays(_motion(2))
    for f, arr in ((mirror.mirror_cond, a["cond"]), (mirror.mirror_x, a["x"])):
        once = f(arr)
        np.testing.assert_array_equal(f(once), arr)
        assert np.abs(once - arr).max() > 0.05
    # every entry is read exactly once (a signed permutation)
    for src in (mirror.COND_SOURCE, mirror.X_SOURCE):
        assert sorted(src.tolist()) == list(range(len(src)))
