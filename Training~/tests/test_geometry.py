import numpy as np
import pytest
import torch

from egomdm_train import body as B
from egomdm_train import canonical as C
from egomdm_train import geometry as G
from egomdm_train import rotations as R
from egomdm_train import sample as S

from test_sample import _scene


def _encoded(seed=0, n=40):
    o, q, root, pos, glob, dev = _scene(seed, n)
    x = S.encode(q, root, o, dev, np.zeros((n, 4)))
    origin, _, yq = C.frame_from_hmd(dev[:, 0, :3], R.normalize(dev[:, 0, 3:]))
    return o, pos, x, origin, yq, glob


def test_points_of_a_ground_truth_sample_are_its_fk_joints_in_the_canonical_frame():
    o, pos, x, origin, yq, glob = _encoded()
    pts = G.decoded_points(torch.from_numpy(x)[None], torch.from_numpy(o)[None])[0].numpy()
    assert pts.shape == (len(x), G.NUM_POINTS, 3)
    iy = R.conj(yq)
    k = 0
    for j in G.TORSO_POINTS + G.ARM_TARGETS:  # relative to the head, from numpy FK of the ground truth
        np.testing.assert_allclose(pts[:, k], R.rotate(iy, pos[:, j] - pos[:, 15]), atol=1e-9)
        k += 1
    for j in G.LEG_TARGETS:                   # relative to the canonical origin
        np.testing.assert_allclose(pts[:, k], R.rotate(iy, pos[:, j] - origin), atol=1e-9)
        k += 1
    for j in G.WRIST_TARGETS:
        np.testing.assert_allclose(pts[:, k], R.rotate(iy, pos[:, j] - pos[:, 15]), atol=1e-9)
        k += 1
    assert k == G.NUM_POINTS


def test_rot6d_to_matrix_matches_the_numpy_decoder():
    r6 = np.random.default_rng(3).normal(size=(50, 6))
    np.testing.assert_allclose(G.rot6d_to_matrix(torch.from_numpy(r6)).numpy(), R.rot6d_to_matrix(r6), atol=1e-12)


def test_a_spine_error_costs_its_lever_arm_and_the_loss_is_zero_at_the_target():
    o, pos, x, origin, yq, glob = _encoded(1, 30)
    xt = torch.from_numpy(x)[None]
    body = torch.from_numpy(o)[None]
    valid = torch.ones(1, len(x), dtype=torch.float64)
    assert float(G.geometry_loss(xt, xt, body, valid, 1.0)[0]) == 0.0
    bent = x.copy()
    s = S._ROT6D_START[3]  # spine1: the whole upper body hangs on it
    q = R.mul(R.from_rot6d(x[:, s:s + 6]), R.from_axis_angle(np.array([1.0, 0, 0]), np.radians(5.0)))
    bent[:, s:s + 6] = R.to_rot6d(q)
    loss, main, _ = G.geometry_loss(torch.from_numpy(bent)[None], xt, body, valid, 0.0)
    # 5 degrees about spine1's local x swings the head about spine1, so the pelvis point (pelvis - head)
    # moves by 2 sin(2.5 deg) times the part of spine1 -> head perpendicular to that axis (closed form).
    p = G.decoded_points(torch.from_numpy(bent)[None], body)[0, :, 0].numpy()
    g = G.decoded_points(xt, body)[0, :, 0].numpy()
    axis = R.rotate(glob[:, 3], np.array([1.0, 0, 0]))
    v = pos[:, 15] - pos[:, 3]
    lever = np.linalg.norm(v - np.sum(v * axis, axis=-1, keepdims=True) * axis, axis=-1)
    np.testing.assert_allclose(np.linalg.norm(p - g, axis=-1), lever * 2 * np.sin(np.radians(2.5)), rtol=1e-6)
    assert float(main) > 0 and float(loss) == float(main)


def test_the_loss_has_gradients_for_the_blocks_it_reads():
    o, pos, x, origin, yq, glob = _encoded(2, 10)
    pred = (torch.from_numpy(x) + 0.05 * torch.randn(len(x), S.X_DIM, dtype=torch.float64))[None].requires_grad_()
    loss, _, _ = G.geometry_loss(pred, torch.from_numpy(x)[None], torch.from_numpy(o)[None],
                                 torch.ones(1, len(x), dtype=torch.float64), 8.0)
    loss.backward()
    g = pred.grad[0].abs().sum(0).numpy()
    blocks = [S.PELVIS_POS, S.REL_POS] + [slice(S._ROT6D_START[j], S._ROT6D_START[j] + 6)
                                          for j in (0, 3, 6, 9, 12, 13, 14)]
    for sl in blocks:
        assert g[sl].max() > 0  # (a collar only turns its shoulder offset, along x: one column)
    # The head's own rotation moves no point (the HMD gives it), nor do contacts, twists and wrist offsets.
    head = slice(S._ROT6D_START[15], S._ROT6D_START[15] + 6)
    for sl in (head, S.CONTACTS, S.TWIST, S.WRIST_IN_CTRL, S.END_ROT):
        assert np.all(g[sl] == 0)


def test_the_leg_weight_scales_only_the_leg_targets():
    o, pos, x, origin, yq, glob = _encoded(3, 12)
    xt, body = torch.from_numpy(x)[None], torch.from_numpy(o)[None]
    valid = torch.ones(1, len(x), dtype=torch.float64)
    knee = x.copy()
    s = S._REL_START[4]  # the left knee's pelvis-relative position: only its IK target (point 13) moves
    knee[:, s] += 0.03
    leg_1 = float(G.geometry_loss(torch.from_numpy(knee)[None], xt, body, valid, 0.0)[0])
    leg_3 = float(G.geometry_loss(torch.from_numpy(knee)[None], xt, body, valid, 0.0, legs=3.0)[0])
    # 3 cm in units of SCALE_M, squared, averaged over the NUM_POINTS points, for every frame
    assert leg_1 == pytest.approx((0.03 / G.SCALE_M) ** 2 / G.NUM_POINTS, rel=1e-9)
    assert leg_3 == pytest.approx(3.0 * leg_1, rel=1e-9)
    elbow = x.copy()
    elbow[:, S._REL_START[18]] += 0.03  # an arm target is not a leg point: the weight leaves it alone
    arm = [float(G.geometry_loss(torch.from_numpy(elbow)[None], xt, body, valid, 0.0, legs=w)[0]) for w in (1, 3)]
    assert arm[0] == pytest.approx(arm[1], rel=1e-12) and arm[0] > 0
    assert G.LEG_POINTS == (13, 14, 15, 16)


def test_the_jerk_weight_reaches_the_geometry_loss():
    o, pos, x, origin, yq, glob = _encoded(3, 12)
    xt, body = torch.from_numpy(x)[None], torch.from_numpy(o)[None]
    valid = torch.ones(1, len(x), dtype=torch.float64)
    knee = x.copy()
    c = 1e-4  # metres per frame^3 on the left knee's target: third difference 6c at every frame
    knee[:, S._REL_START[4]] += c * np.arange(len(x), dtype=np.float64) ** 3
    plain = float(G.geometry_loss(torch.from_numpy(knee)[None], xt, body, valid, 0.0)[0])
    jerk = float(G.geometry_loss(torch.from_numpy(knee)[None], xt, body, valid, 0.0, w_jerk=2.0)[0])
    assert jerk - plain == pytest.approx(2.0 * (6.0 * c / G.SCALE_M) ** 2 / G.NUM_POINTS, rel=1e-6)
