import numpy as np

from egomdm_train import rotations as R

RNG = np.random.default_rng(7)


def _rand_q(n):
    return R.normalize(RNG.normal(size=(n, 4)))


def _same_rotation(a, b):
    return np.abs(np.abs(R.dot(a, b)) - 1.0).max()


def test_mul_matches_matrix_product():
    a, b = _rand_q(200), _rand_q(200)
    assert np.abs(R.to_matrix(R.mul(a, b)) - R.to_matrix(a) @ R.to_matrix(b)).max() < 1e-12


def test_mul_applies_right_operand_first():
    qx = R.from_axis_angle([1, 0, 0], np.pi / 2)
    qy = R.from_axis_angle([0, 1, 0], np.pi / 2)
    v = R.rotate(R.mul(qy, qx), [0, 1, 0])  # x first: Y -> Z, then y: Z -> X
    assert np.allclose(v, [1, 0, 0])


def test_rotate_closed_form_about_y():
    q = R.from_axis_angle([0, 1, 0], 0.3)
    assert np.allclose(R.rotate(q, [0, 0, 1]), [np.sin(0.3), 0, np.cos(0.3)])
    assert np.allclose(R.yaw(0.3), q)


def test_matrix_round_trip_including_half_turns():
    q = np.concatenate([_rand_q(500), R.from_axis_angle(np.eye(3), np.pi), [[0, 0, 0, 1.0]]])
    assert _same_rotation(q, R.from_matrix(R.to_matrix(q))) < 1e-12


def test_rot6d_layout_and_round_trip():
    q = _rand_q(300)
    r6 = R.to_rot6d(q)
    m = R.to_matrix(q)
    assert np.allclose(r6[:, 0:3], R.rotate(q, [1, 0, 0]))
    assert np.allclose(r6[:, 3:6], m[:, :, 1])
    assert _same_rotation(q, R.from_rot6d(r6)) < 1e-12
    noisy = r6 * 1.7 + RNG.normal(scale=0.01, size=r6.shape)
    assert _same_rotation(q, R.from_rot6d(noisy)) < 1e-3


def test_rot6d_degenerate_gives_identity():
    out = R.from_rot6d(np.array([[0, 0, 0, 0, 1, 0], [1, 0, 0, 2, 0, 0], [np.nan] * 6]))
    assert np.allclose(out, [0, 0, 0, 1])


def test_normalize_fallback():
    assert np.allclose(R.normalize([[0, 0, 0, 0], [np.inf, 0, 0, 1]]), [0, 0, 0, 1])


def test_rotvec_round_trip():
    r = RNG.normal(size=(100, 3))
    r *= (np.pi * 0.99 * RNG.random((100, 1))) / np.linalg.norm(r, axis=-1, keepdims=True)
    assert np.abs(R.to_rotvec(R.from_rotvec(r)) - r).max() < 1e-10
    assert np.allclose(R.to_rotvec(R.identity()), 0)


def test_slerp_endpoints_midpoint_shortest_arc():
    a = R.from_axis_angle([0, 0, 1], 0.2)
    b = R.from_axis_angle([0, 0, 1], 1.0)
    assert np.allclose(R.slerp(a, b, 0.5), R.from_axis_angle([0, 0, 1], 0.6))
    assert _same_rotation(R.slerp(a, -b, 0.5), R.from_axis_angle([0, 0, 1], 0.6)) < 1e-12
    assert np.allclose(R.slerp(a, a, 0.3), a)


def test_from_to_rotates_onto_target_and_handles_antiparallel():
    a = RNG.normal(size=(100, 3))
    b = RNG.normal(size=(100, 3))
    q = R.from_to(a, b)
    assert np.allclose(R.rotate(q, a / np.linalg.norm(a, axis=-1, keepdims=True)),
                       b / np.linalg.norm(b, axis=-1, keepdims=True))
    for v in ([1, 0, 0], [0, 0.3, 0], [0.2, -0.5, 0.1]):
        v = np.array(v, float)
        q = R.from_to(v, -v)
        assert np.allclose(R.rotate(q, v), -v)
    assert np.allclose(R.from_to([1, 0, 0], [2, 0, 0]), [0, 0, 0, 1])


def test_swing_twist_compose_and_axis_properties():
    q = _rand_q(200)
    n = R.normalize_vec(RNG.normal(size=(200, 3)))
    s, t = R.swing_twist(q, n)
    assert _same_rotation(R.mul(s, t), q) < 1e-12
    assert np.abs(np.sum(s[:, :3] * n, axis=-1)).max() < 1e-12  # swing axis is perpendicular to n
    assert np.abs(np.cross(t[:, :3], n)).max() < 1e-12         # twist axis is along n
    theta = R.twist_angle(q, n)
    assert _same_rotation(R.from_axis_angle(n, theta), t) < 1e-12


def test_frame_columns_orthonormal_right_handed_formula():
    f = R.frame([0, -2, 0], [0.3, 0.1, 1])
    assert np.allclose(f[:, 0], [0, -1, 0])
    assert np.allclose(f[:, 1], np.array([0.3, 0, 1]) / np.linalg.norm([0.3, 0, 1]))
    assert np.allclose(f[:, 2], np.cross(f[:, 0], f[:, 1]))
    assert np.allclose(f.T @ f, np.eye(3))
    assert np.allclose(R.frame([1, 0, 0], [0, 1, 0]), np.eye(3))
    assert np.all(np.isfinite(R.frame([0, 1, 0], [0, 2, 0])))


# ---- canonical frame (signals.md), kept here beside the rotation primitives it is built from ----

from egomdm_train import canonical as C  # noqa: E402


def test_heading_yaw_of_pure_yaw_and_pitched_heads():
    assert np.allclose(C.heading_yaw(R.yaw(np.array([0.3, -2.0, 3.0]))), [0.3, -2.0, 3.0])
    # looking straight down (pitch +90 about X) keeps the heading of the yaw it came with
    down = R.mul(R.yaw(0.7), R.from_axis_angle([1, 0, 0], np.pi / 2))
    up = R.mul(R.yaw(0.7), R.from_axis_angle([1, 0, 0], -np.pi / 2))
    past = R.mul(R.yaw(0.7), R.from_axis_angle([1, 0, 0], 0.6 * np.pi))
    assert np.allclose(C.heading_yaw(np.stack([down, up, past])), 0.7)
    assert C.heading_yaw(R.identity()) == 0.0


def test_canonical_round_trip_and_invariance():
    rng = np.random.default_rng(3)
    hmd_p, hmd_q = rng.normal(size=(50, 3)), R.normalize(rng.normal(size=(50, 4)))
    p = rng.normal(size=(50, 3))
    o, yaw, yq = C.frame_from_hmd(hmd_p, hmd_q)
    assert np.allclose(o[:, 1], 0) and np.allclose(o[:, [0, 2]], hmd_p[:, [0, 2]])
    pc = C.point_to_canonical(p, o, yq)
    assert np.allclose(C.point_from_canonical(pc, o, yq), p)
    g = R.yaw(1.1)
    shift = np.array([0.4, 0.0, -2.0])
    o2, _, yq2 = C.frame_from_hmd(R.rotate(g, hmd_p) + shift, R.mul(g, hmd_q))
    assert np.allclose(C.point_to_canonical(R.rotate(g, p) + shift, o2, yq2), pc)
    assert np.allclose(R.to_rot6d(C.rotation_to_canonical(R.mul(g, hmd_q), yq2)),
                       R.to_rot6d(C.rotation_to_canonical(hmd_q, yq)))
