import numpy as np

from egomdm_train import body as B
from egomdm_train import rotations as R
from egomdm_train import sample as S


def _pose(rng, n):
    """Random plausible poses: joint rotations of up to ~1 rad, elbows/knees bent 10..160 degrees."""
    q = R.from_rotvec(rng.normal(scale=0.4, size=(n, 22, 3)))
    q[:, 10:12] = R.IDENTITY
    for j, axis in ((18, [0, 1, 0]), (19, [0, 1, 0]), (4, [1, 0, 0]), (5, [1, 0, 0])):
        bend = np.radians(rng.uniform(10, 160, size=n))
        sign = -1.0 if j in (18, 4, 5) else 1.0
        twist = R.from_axis_angle(B.REST_DIRECTION[j], rng.uniform(-1, 1, size=n))
        q[:, j] = R.mul(R.from_axis_angle(np.array(axis, float), sign * bend), twist)
    return q


def _scene(seed=0, n=120):
    rng = np.random.default_rng(seed)
    o = B.default_offsets() * rng.uniform(0.85, 1.15, size=(22, 1))
    q = _pose(rng, n)
    root = rng.normal(size=(n, 3))
    pos, glob = B.fk(o, root, q)
    dev = np.zeros((n, 3, 7))
    # the HMD as devices.synthesize places it, so the decoder's head anchor (head_from_hmd) is exact
    dev[:, 0, :3] = pos[:, 15] + R.rotate(glob[:, 15], np.array([0, 0.08, 0.09]) * B.height(o) / 1.70)
    dev[:, 0, 3:] = glob[:, 15]
    for side, wrist in ((1, 20), (2, 21)):
        dev[:, side, 3:] = glob[:, wrist]
        dev[:, side, :3] = pos[:, wrist] + R.rotate(glob[:, wrist], [0.08 * (2 * side - 3), -0.03, 0])
    return o, q, root, pos, glob, dev


def test_layout_blocks_tile_the_sample():
    used = np.zeros(S.X_DIM, int)
    for sl in (S.CONTACTS, S.PELVIS_POS, S.TORSO_ROT, S.END_ROT, S.REL_POS, S.WRIST_IN_CTRL, S.TWIST):
        used[sl] += 1
    assert np.all(used == 1)


def test_decode_of_encode_reproduces_ground_truth():
    o, q, root, pos, glob, dev = _scene()
    x = S.encode(q, root, o, dev, S.contacts_from_positions(pos))
    hard = S.IkSettings(limbs=S.IkSettings().limbs[:2] + (S.LimbSettings(),) * 2)  # the exact inverse: no soft reach
    for masks in (np.ones((len(q), 2)), np.zeros((len(q), 2))):
        d = S.decode(x, dev, masks, o, hard)
        assert np.abs(d["positions"] - pos).max() < 1e-4
        assert np.abs(np.abs(R.dot(d["local_rot"], q)) - 1).max() < 1e-8
        assert np.abs(d["root_pos"] - root).max() < 1e-9


def test_encode_is_invariant_to_global_yaw_and_floor_translation():
    o, q, root, pos, glob, dev = _scene(1, 30)
    x = S.encode(q, root, o, dev, np.zeros((30, 4)))
    g, t = R.yaw(2.2), np.array([1.5, 0.0, -0.7])
    q2 = q.copy()
    q2[:, 0] = R.mul(g, q[:, 0])
    dev2 = dev.copy()
    dev2[..., :3] = R.rotate(g, dev[..., :3]) + t
    dev2[..., 3:] = R.mul(g, dev[..., 3:])
    x2 = S.encode(q2, R.rotate(g, root) + t, o, dev2, np.zeros((30, 4)))
    assert np.abs(x2 - x).max() < 1e-9


def test_tracked_controller_moves_the_wrist_onto_its_target():
    o, q, root, pos, glob, dev = _scene(2, 40)
    x = S.encode(q, root, o, dev, np.zeros((40, 4)))
    x[:, S._REL_START[20]:S._REL_START[20] + 3] += 0.05   # network's left wrist is off by ~9 cm
    d = S.decode(x, dev, np.ones((40, 2)), o)
    assert np.abs(d["positions"][:, 20] - pos[:, 20]).max() < 1e-4
    d = S.decode(x, dev, np.array([[0.0, 1.0]] * 40), o)   # masked: the network's wrist wins
    assert np.linalg.norm(d["positions"][:, 20] - pos[:, 20], axis=-1).min() > 0.01
    half = S.IkSettings(limbs=(S.LimbSettings(target_weight=0.5),) + S.IkSettings().limbs[1:])
    d = S.decode(x, dev, np.ones((40, 2)), o, half)
    err = np.linalg.norm(d["positions"][:, 20] - pos[:, 20], axis=-1)
    assert np.all((err > 0.02) & (err < 0.06))


def _limb_case(rng, n):
    o = B.default_offsets()
    pa = np.zeros((n, 3))
    g_parent = R.normalize(rng.normal(size=(n, 4)))
    child = rng.normal(size=(n, 3)) * 0.4
    mid = rng.normal(size=(n, 3)) * 0.3
    pole = R.rotate(g_parent, [0, 0, -1.0])
    return o, pa, g_parent, mid, child, pole


def test_orbit_mid_joint_matches_brute_force_and_keeps_lengths():
    rng = np.random.default_rng(5)
    n = 50
    o, pa, gp, mid_t, child_t, pole = _limb_case(rng, n)
    st = S.LimbSettings()
    mid, child = S.solve_limb(pa, gp, o, B.LEFT_ARM, mid_t, child_t, pole, st)
    lu, ll = np.linalg.norm(o[18]), np.linalg.norm(o[20])
    assert np.allclose(np.linalg.norm(mid - pa, axis=-1), lu, atol=1e-9)
    assert np.allclose(np.linalg.norm(child - mid, axis=-1), ll, atol=1e-9)
    phis = np.linspace(0, 2 * np.pi, 10000, endpoint=False)
    for i in range(n):
        # independent parameterisation of the circle of mid joints around the clamped parent-child axis
        c = child[i] - pa[i]
        r = np.linalg.norm(c)
        u = c / r
        h = (lu * lu + r * r - ll * ll) / (2 * r)
        rho = np.sqrt(max(lu * lu - h * h, 0))
        e1 = np.cross(u, [0.3, 0.5, 0.8])
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(u, e1)
        circle = pa[i] + h * u + rho * (np.cos(phis)[:, None] * e1 + np.sin(phis)[:, None] * e2)
        best = circle[np.argmin(np.linalg.norm(circle - mid_t[i], axis=-1))]
        assert np.linalg.norm(best - mid[i]) < 2 * np.pi * rho / 10000 + 1e-9


def test_unreachable_and_degenerate_targets_are_clamped_and_finite():
    o = B.default_offsets()
    lu, ll = np.linalg.norm(o[18]), np.linalg.norm(o[20])
    gp = R.identity((4,))
    pa = np.zeros((4, 3))
    child_t = np.array([[-5.0, 0, 0], [0, 0, 0], [-0.3, 0, 0], [-1e-9, 0, 0]])
    mid_t = np.array([[-2.0, 0, 0], [0, 0, 0], [-0.1, 0, 0], [0, 0, 0]])  # on the axis, or at the parent
    pole = np.tile([0, 0, -1.0], (4, 1))
    mid, child = S.solve_limb(pa, gp, o, B.LEFT_ARM, mid_t, child_t, pole, S.LimbSettings())
    assert np.all(np.isfinite(mid)) and np.all(np.isfinite(child))
    assert np.allclose(child[0], [-(lu + ll) * 0.9999, 0, 0])
    # mid on the axis bends towards the pole (-Z for arms)
    assert mid[2, 2] < -0.05 and mid[0, 2] < 0
    # target at the parent: rest direction (-X for the left arm), shortest reach the bend limit allows
    r_min = np.sqrt(lu * lu + ll * ll + 2 * lu * ll * np.cos(np.radians(175)))
    assert np.allclose(child[1], [-r_min, 0, 0])
    assert np.allclose(np.linalg.norm(mid - pa, axis=-1), lu)
    assert np.allclose(np.linalg.norm(child - mid, axis=-1), ll)


def test_bend_limits_clamp_reach():
    o = B.default_offsets()
    lu, ll = np.linalg.norm(o[4]), np.linalg.norm(o[7])
    st = S.LimbSettings(min_bend_degrees=20, max_bend_degrees=90)
    child_t = np.array([[0, -1.0, 0], [0, -0.05, 0]])
    mid, child = S.solve_limb(np.zeros((2, 3)), R.identity((2,)), o, B.LEFT_LEG, child_t * 0.5, child_t,
                              np.tile([0, 0, 1.0], (2, 1)), st)
    r = np.linalg.norm(child, axis=-1)
    assert np.allclose(r, [np.sqrt(lu**2 + ll**2 + 2 * lu * ll * np.cos(np.radians(20))), np.hypot(lu, ll)])


def test_soft_reach_matches_its_closed_form_and_bounds_the_reach():
    hi, w = 0.8, 0.008
    d = np.linspace(0.0, 2.0, 20001)
    r = S.soft_reach(d, hi, w)
    start = hi - w
    below = d <= start
    assert np.array_equal(r[below], d[below])                       # untouched short of the zone
    inside = ~below
    assert np.allclose(r[inside], start + w * (1 - np.exp(-(d[inside] - start) / w)), rtol=0, atol=1e-15)
    assert np.all(r <= hi) and np.all(np.diff(r) >= 0)               # never passes the cap, never turns back
    assert np.all(r[d < hi + 20 * w] < hi)                           # nor reaches it within float64 reach
    h = 1e-7
    slope = (S.soft_reach(start + h, hi, w) - S.soft_reach(start, hi, w)) / h
    assert abs(slope - 1.0) < 1e-4                                   # leaves the knee point with slope 1
    assert hi - r[-1] < 1e-12                                        # and approaches the cap
    assert abs((hi - S.soft_reach(hi, hi, w)) - w / np.e) < 1e-12   # at the cap it is w/e short
    assert S.soft_reach(0.9, hi, 0.0) == 0.9 and S.soft_reach(0.9, hi, np.nan) == 0.9


def test_leg_softness_takes_the_tremor_out_of_a_nearly_straight_knee():
    # At full extension the knee's distance from the hip-ankle axis goes as sqrt(slack): 1 mm of ankle motion
    # there swings the hard-capped knee by centimetres; the soft reach bounds that gain.
    o = B.default_offsets()
    lu, ll = np.linalg.norm(o[4]), np.linalg.norm(o[7])
    length = lu + ll
    dist = np.linspace(0.990, 0.9999, 200) * length
    child_t = np.stack([np.zeros_like(dist), -dist, np.zeros_like(dist)], axis=-1)
    mid_t = child_t * 0.5 + np.array([0.0, 0.0, 0.1])
    n = len(dist)
    knees = {}
    for soft in (0.0, S.LEG_SOFTNESS):
        mid, child = S.solve_limb(np.zeros((n, 3)), R.identity((n,)), o, B.LEFT_LEG, mid_t, child_t,
                                  np.tile([0, 0, 1.0], (n, 1)), S.LimbSettings(softness=soft))
        assert np.allclose(np.linalg.norm(mid, axis=-1), lu) and np.allclose(np.linalg.norm(child - mid, axis=-1), ll)
        knees[soft] = mid[:, 2]
    gain = {k: np.max(np.abs(np.diff(v)) / np.diff(dist)) for k, v in knees.items()}
    assert gain[0.0] > 4 * gain[S.LEG_SOFTNESS], gain


def test_limb_defaults_and_sanitising_of_the_softness():
    ik = S.IkSettings()
    assert [st.softness for st in ik.limbs] == [0.0, 0.0, S.LEG_SOFTNESS, S.LEG_SOFTNESS]
    assert S.LimbSettings(softness=np.nan).sanitized(S.LEG_DEFAULT).softness == S.LEG_SOFTNESS
    assert S.LimbSettings(softness=np.nan).sanitized().softness == 0.0
    assert S.LimbSettings(softness=3.0).sanitized().softness == S.MAX_SOFTNESS
    assert S.LimbSettings(softness=-1.0).sanitized().softness == 0.0


def test_decode_bad_input_stays_finite():
    o, q, root, pos, glob, dev = _scene(3, 5)
    x = np.zeros((5, S.X_DIM))
    x[1] = np.nan
    x[2] = 1e30
    dev = dev.copy()
    dev[3, 1, :3] = np.nan                 # a broken controller counts as masked
    d = S.decode(x, dev, np.ones((5, 2)), o)
    for k in ("positions", "local_rot", "global_rot"):
        assert np.all(np.isfinite(d[k]))
    for j in range(1, 22):
        bl = np.linalg.norm(d["positions"][:, j] - d["positions"][:, B.PARENTS[j]], axis=-1)
        assert np.allclose(bl[[0, 1, 3, 4]], np.linalg.norm(o[j]))


def test_contacts_from_positions_fixture():
    j = np.zeros((4, 22, 3))
    j[1, 7] = [0.005, 0, 0]      # L_ankle moves 5 mm: contact
    j[2, 8] = [0.0, 0.02, 0]     # R_ankle moves 2 cm at frame 2, back at frame 3
    j[:, 10, 0] = [0, 0.02, 0.04, 0.06]
    c = S.contacts_from_positions(j)
    assert c.tolist() == [[1, 1, 0, 1], [1, 1, 0, 1], [1, 0, 0, 1], [1, 0, 0, 1]]


# Float32-exact inputs, float64 decoding: another CPU's vectorised maths may round an input to the neighbouring
# float32, which moves the outputs by about that float32 ulp.
DECODE_RTOL, DECODE_EXACT = 1e-6, ("cases",)


def test_golden_decode_comparison_holds_with_transcendentals_one_ulp_off(tmp_path, transcendentals_one_ulp_off):
    from egomdm_train import golden_decode as G
    from egomdm_train.golden_format import assert_matches_committed
    G.write(str(tmp_path))
    assert_matches_committed(G.NAME, str(tmp_path), rtol=DECODE_RTOL, exact=DECODE_EXACT)


def test_golden_decode_file_is_reproducible_and_sane(tmp_path):
    from egomdm_train import golden_decode as G
    from egomdm_train.golden_format import assert_matches_committed
    G.write(str(tmp_path))
    fresh = assert_matches_committed(G.NAME, str(tmp_path), rtol=DECODE_RTOL, exact=DECODE_EXACT)
    o = fresh["body_offsets"].reshape(22, 3)
    for i in range(int(fresh["cases"][0])):
        p = fresh[f"positions_{i}"].reshape(22, 3)
        assert np.all(np.isfinite(p))
        for j in range(1, 22):
            assert abs(np.linalg.norm(p[j] - p[B.PARENTS[j]]) - np.linalg.norm(o[j])) < 1e-9
    # case 2: the right arm is stretched to the reach cap towards the far controller
    p = fresh["positions_2"].reshape(22, 3)
    lu, ll = np.linalg.norm(o[19]), np.linalg.norm(o[21])
    assert abs(np.linalg.norm(p[21] - p[17]) - (lu + ll) * 0.9999) < 1e-9
    # case 10: both ankles inside the legs' soft zone, so the file checks SoftReach: each ankle stops short of
    # its target by the closed form's amount, where a hard reach would put it on the target
    x = fresh["x0_10"]
    p = fresh["positions_10"].reshape(22, 3)
    frame = fresh["frame_10"]
    for hip, knee, ankle, share in ((1, 4, 7, 0.995), (2, 5, 8, 0.9995)):
        length = np.linalg.norm(o[knee]) + np.linalg.norm(o[ankle])
        got = np.linalg.norm(p[ankle] - p[hip])
        want = S.soft_reach(share * length, 0.9999 * length, S.LEG_SOFTNESS * length)
        assert abs(got - want) < 2e-6 and share * length - got > 5e-4, (ankle, got, want)


def test_golden_decode_anchored_cases_put_the_head_at_the_hmd(tmp_path):
    import os
    from egomdm_train import golden_decode as G
    from egomdm_train.golden_format import read_golden
    G.write(str(tmp_path))
    g = read_golden(os.path.join(str(tmp_path), G.NAME))
    o = g["body_offsets"].reshape(22, 3)
    for i in range(int(g["cases"][0])):
        hmd = g[f"hmd_{i}"]
        head = S.head_from_hmd(hmd[None, :3], hmd[None, 3:], o)[0]
        p = g[f"anchored_positions_{i}"].reshape(22, 3)
        assert np.linalg.norm(p[15] - head) < 1e-9, i
        for j in range(1, 22):
            assert abs(np.linalg.norm(p[j] - p[B.PARENTS[j]]) - np.linalg.norm(o[j])) < 1e-9
    # case 8: HMD 12 cm down: the torso follows it, the ankles stay on their (reachable) targets
    free, anch = g["positions_8"].reshape(22, 3), g["anchored_positions_8"].reshape(22, 3)
    assert anch[0, 1] < free[0, 1] - 0.08
    for ankle in (7, 8):
        assert np.linalg.norm(anch[ankle] - free[ankle]) < 1e-6
    # case 9: HMD 25 cm up: the legs are stretched to their reach cap and the ankles are lifted
    anch = g["anchored_positions_9"].reshape(22, 3)
    for hip, knee, ankle in ((1, 4, 7), (2, 5, 8)):
        reach = (np.linalg.norm(o[knee]) + np.linalg.norm(o[ankle])) * 0.9999
        assert abs(np.linalg.norm(anch[ankle] - anch[hip]) - reach) < 1e-9


def test_head_anchor_weight_zero_or_no_target_changes_nothing():
    rng = np.random.default_rng(5)
    o = B.default_offsets()
    n = 6
    x = rng.normal(scale=0.2, size=(n, 125))
    x[:, 7:55] = np.tile(np.array([1.0, 0, 0, 0, 1.0, 0]), 8)
    origin = rng.normal(size=(n, 3)); origin[:, 1] = 0.0
    yaw = rng.uniform(-3, 3, size=n)
    cpos, crot = rng.normal(size=(n, 2, 3)), R.normalize(rng.normal(size=(n, 2, 4)))
    masks = np.ones((n, 2))
    head = rng.normal(size=(n, 3))
    free = S.decode_in_frame(x, origin, yaw, cpos, crot, masks, o)["positions"]
    off = S.IkSettings(head_anchor_weight=0.0)
    np.testing.assert_array_equal(S.decode_in_frame(x, origin, yaw, cpos, crot, masks, o, off, head)["positions"], free)
    nan_head = np.full((n, 3), np.nan)
    np.testing.assert_array_equal(S.decode_in_frame(x, origin, yaw, cpos, crot, masks, o, None, nan_head)["positions"],
                                  free)
    half = S.decode_in_frame(x, origin, yaw, cpos, crot, masks, o, S.IkSettings(head_anchor_weight=0.5), head)
    full = S.decode_in_frame(x, origin, yaw, cpos, crot, masks, o, None, head)
    np.testing.assert_allclose(full["positions"][:, 15], head, atol=1e-9)
    np.testing.assert_allclose(half["positions"][:, 15], 0.5 * (head + free[:, 15]), atol=1e-9)
