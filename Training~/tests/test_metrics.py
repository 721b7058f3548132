import numpy as np
import pytest

from egomdm_train import metrics as M


def test_position_errors_by_group():
    gt = np.zeros((4, 22, 3))
    pred = gt.copy()
    pred[:, 0] = [0.03, 0.04, 0.0]      # 5 cm on the root only
    pred[:, 7] = [0.0, 0.0, 0.10]       # 10 cm on L_ankle (lower)
    r = M.compute(pred, gt)
    assert r["MPJPE"] == pytest.approx(15 / 22)
    assert r["UPE"] == pytest.approx(5 / 14)
    assert r["LPE"] == pytest.approx(10 / 8)
    assert r["RPE"] == pytest.approx(5)
    assert r["HPE"] == pytest.approx(0)
    assert r["MPJVE"] == pytest.approx(0)  # constant offsets have no velocity error


def test_velocity_jitter_skate_on_linear_drift():
    t = np.arange(6, dtype=float)
    gt = np.zeros((6, 22, 3))
    pred = np.zeros((6, 22, 3))
    pred[..., 0] = 0.01 * t[:, None]    # every joint drifts 1 cm per frame along X
    r = M.compute(pred, gt)
    assert r["MPJVE"] == pytest.approx(60.0)   # 1 cm/frame * 60 frames/s
    assert r["Jitter"] == pytest.approx(0.0, abs=1e-9)
    assert r["Skate"] == pytest.approx(1.0)    # gt static: every foot frame is a contact, 1 cm slides
    gt[..., 1] = 0.02 * t[:, None]             # gt feet now move 2 cm/frame: no contacts at all
    assert np.isnan(M.compute(pred, gt)["Skate"])


def test_jitter_of_a_cubic():
    t = np.arange(5, dtype=float)
    pred = np.zeros((5, 22, 3))
    pred[:, 3, 2] = 0.001 * t ** 3          # third difference of t^3 is 6 -> 0.006 m per frame^3
    r = M.compute(pred, pred)
    # 0.006 * 60^3 = 1296 m/s^3 = 12.96 (10^2 m/s^3) on one of 22 joints
    assert r["Jitter"] == pytest.approx(12.96 / 22)
    assert r["MPJVE"] == 0 and r["MPJPE"] == 0


def test_ground_penetration_floating():
    pred = np.full((2, 22, 3), 0.5)
    pred[0, 10, 1] = -0.02                 # frame 0: 2 cm below the floor
    pred[1, :, 1] = 0.04 + np.arange(22)   # frame 1: lowest joint 4 cm above
    r = M.compute(pred, pred)
    assert r["Penetration"] == pytest.approx(1.0)
    assert r["Floating"] == pytest.approx(2.0)
    assert r["Ground"] == pytest.approx(1.5)


def test_masked_hand_error_and_diversity():
    gt = np.zeros((4, 22, 3))
    pred = gt.copy()
    pred[:, 20, 0] = 0.02
    pred[:, 21, 0] = 0.04
    masks = np.array([[1, 1], [0, 1], [0, 1], [1, 0]])
    r = M.compute(pred, gt, masks)
    assert r["HPE_masked"] == pytest.approx((2 + 2 + 4) / 3)
    assert np.isnan(M.compute(pred, gt, np.ones((4, 2)))["HPE_masked"])
    s = np.zeros((3, 4, 22, 3))
    s[1, :, :, 0] = 0.01
    s[2, :, :, 0] = 0.03
    s[2, :, 0, 0] = 5.0                    # the pelvis is upper body: ignored by Diversity
    assert M.diversity(s) == pytest.approx(2.0)


def test_accumulator_weights_terms_not_clips():
    gt = np.zeros((2, 22, 3))
    a = gt + 0.01
    acc = M.MetricAccumulator()
    acc.add(a[:1], gt[:1])
    acc.add(np.zeros((3, 22, 3)), np.zeros((3, 22, 3)))
    assert acc.result()["RPE"] == pytest.approx(np.sqrt(3) * 1.0 / 4)


def test_non_finite_frames_are_skipped_and_restart_derivatives():
    t = np.arange(7, dtype=float)
    pred = np.zeros((7, 22, 3))
    pred[..., 0] = 0.01 * t[:, None]
    pred[3] = np.nan
    acc = M.MetricAccumulator()
    acc.add(pred, np.zeros_like(pred))
    r = acc.result()
    assert acc.skipped_frames == 1
    # runs 0..2 and 4..6 each give 2 velocity steps of 60 cm/s; the NaN frame contributes nothing
    assert r["MPJVE"] == pytest.approx(60.0)
    assert r["MPJPE"] == pytest.approx(np.mean([0, 1, 2, 4, 5, 6]))


def test_clip_offset_free_error_removes_a_constant_offset_in_the_heading_frame_only():
    from egomdm_train import rotations as R
    rng = np.random.default_rng(2)
    n = 30
    gt = rng.normal(size=(n, 22, 3))
    heading = R.yaw(np.linspace(0.0, 3.0, n))           # the user turns half a circle
    offset = np.array([0.0, 0.0, 0.04])                 # 4 cm "forward" of the user, every frame
    pred = gt + R.rotate(heading[:, None, :], np.broadcast_to(offset, (n, 22, 3)))
    s, c = M.clip_offset_free_terms(pred, gt, heading)
    assert c == n * 22 and s / c == pytest.approx(0.0, abs=1e-9)
    assert M.compute(pred, gt)["MPJPE"] == pytest.approx(4.0)
    # The same offset fixed in the world is not constant in the heading frame: most of it stays.
    world = gt + offset
    s, c = M.clip_offset_free_terms(world, gt, heading)
    assert 1.5 < s / c < 4.0
    # Zero-mean error: only its mean over the clip goes, so it stays about as large (closed form: the
    # mean of |e - mean e| for alternating +-d is d exactly).
    alt = gt.copy()
    alt[0::2, :, 0] += 0.02
    alt[1::2, :, 0] -= 0.02
    s, c = M.clip_offset_free_terms(alt, gt, R.yaw(np.zeros(n)), joints=(3, 7))
    assert c == 2 * n and s / c == pytest.approx(2.0)


def test_per_joint_pe_and_jitter_match_closed_forms_and_average_to_the_totals():
    n = 40
    t = np.arange(n) / M.FPS
    gt = np.zeros((n, 22, 3))
    pred = gt.copy()
    pred[:, 5, 0] = 0.02                          # a constant 2 cm error on one joint
    a = 3.0                                        # m/s^3: x = a t^3 / 6 has a third difference of a dt^3
    pred[:, 9, 1] = a * t ** 3 / 6.0
    acc = M.MetricAccumulator()
    acc.add(pred[:20], gt[:20])
    acc.add(pred[20:], gt[20:])                    # two clips: no derivative across the border
    per = acc.per_joint()
    assert per["PE"][5] == pytest.approx(2.0)
    assert per["Jitter"][9] == pytest.approx(a / 100.0, rel=1e-6)
    others = [j for j in range(22) if j not in (5, 9)]
    assert np.all(per["Jitter"][others] == 0) and np.all(per["PE"][others] == 0)
    res = acc.result()
    assert per["PE"].mean() == pytest.approx(res["MPJPE"]) and per["Jitter"].mean() == pytest.approx(res["Jitter"])
    assert np.all(np.isnan(M.MetricAccumulator().per_joint()["PE"]))


def test_ground_truth_jitter_of_a_cubic_is_six_times_its_coefficient():
    from egomdm_train import metrics as MM
    c = 50.0
    t = np.arange(12) / 60.0
    d = np.array([1.0, 2.0, 2.0]) / 3.0
    gt = np.zeros((12, 22, 3)) + np.array([0.0, 1.0, 0.0]) + (c * t ** 3)[:, None, None] * d
    pred = gt + 0.01 * np.random.default_rng(0).normal(size=gt.shape)
    acc = MM.MetricAccumulator()
    acc.add(pred, gt)
    g = acc.ground_truth_result()
    assert abs(g["Jitter"] - 6 * c / 100) < 1e-6
    assert g["MPJPE"] == 0 and acc.result()["Jitter"] > 10 * g["Jitter"]


def test_golden_metrics_file_is_reproducible(tmp_path):
    from egomdm_train import golden_metrics as GM
    from egomdm_train.golden_format import assert_matches_committed
    GM.write(str(tmp_path))
    fresh = assert_matches_committed(GM.NAME, str(tmp_path), rtol=1e-9, exact=("sequences", "nan_frame", "masks"))
    assert fresh["gt_Jitter"][0] > 0 and fresh["gt_Skate"][0] > 0 and fresh["pred_Jitter"][0] > fresh["gt_Jitter"][0]


def test_golden_metrics_comparison_holds_with_transcendentals_one_ulp_off(tmp_path, transcendentals_one_ulp_off):
    from egomdm_train import golden_metrics as GM
    from egomdm_train.golden_format import assert_matches_committed
    GM.write(str(tmp_path))
    assert_matches_committed(GM.NAME, str(tmp_path), rtol=1e-6, exact=("sequences", "nan_frame", "masks"))
