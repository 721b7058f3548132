import os

import numpy as np
import pytest

from egomdm_train import augment, body, bvh, retarget
from egomdm_train import rotations as R
from egomdm_train.skeleton_map import load_skeleton_map

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data", "mocap")
CASES = {
    "bandai": ("bandai", "data/dataset-2_walk-turn-left_feminine_001.bvh"),
    "cmu": ("cmu", "train_data_bvh/indian/13.bvh"),
}
have_data = pytest.mark.skipif(not os.path.isdir(DATA), reason="mocap not unpacked")


def _load(name, frames=240):
    folder, rel = CASES[name]
    skel = load_skeleton_map(name)
    ref = bvh.load_bvh(os.path.join(DATA, folder, skel.reference_clip))
    clip = bvh.load_bvh(os.path.join(DATA, folder, rel))
    clip.motion = clip.motion[skel.skip_frames:skel.skip_frames + frames]
    return skel, ref, clip


@have_data
@pytest.mark.parametrize("name", sorted(CASES))
def test_fk_with_our_offsets_reproduces_bvh_positions(name):
    skel, ref, clip = _load(name)
    offsets, local, root, bvh_pos = retarget.retarget_frames(clip, skel, ref)
    pos, _ = body.fk(offsets, root, local)
    err = np.linalg.norm(pos - bvh_pos, axis=-1)
    assert err.max() < 1e-3, f"max {err.max() * 1000:.3f} mm at joint {np.unravel_index(err.argmax(), err.shape)}"
    # main children along the table's rest directions
    for j in range(1, 22):
        d = body.rest_direction_of_child(j)
        if d is not None:
            np.testing.assert_allclose(np.cross(offsets[j], d), 0.0, atol=1e-12)
            assert offsets[j] @ d > 0.0


@have_data
@pytest.mark.parametrize("name", sorted(CASES))
def test_reference_pose_frames_face_forward(name):
    skel, ref, _ = _load(name)
    offsets, local, root, pos = retarget.retarget_frames(ref, skel, ref)
    k = min(skel.reference_frame, ref.num_frames - 1)
    _, glob = body.fk(offsets, root[k:k + 1], local[k:k + 1])
    fwd = retarget.body_forward(pos[k])
    for j in range(22):
        if body.MAIN_CHILD[j] < 0 or j in (7, 8):
            continue
        # hint axis of our frame (+Z) along the body's forward, primary axis toward the main child
        hint = R.rotate(glob[0, j], np.array([0.0, 0.0, 1.0]))
        assert hint @ fwd > 0.999 or abs((pos[k, body.MAIN_CHILD[j]] - pos[k, j]) @ fwd) > 1e-3, j
    # body frame: +X from the left hip toward the right hip, +Y up, +Z forward (Unity's axes)
    assert pos[k, 2, 0] - pos[k, 1, 0] > 0 or fwd[2] < 0
    assert pos[k, 15, 1] > pos[k, 0, 1] > pos[k, 10, 1]


@have_data
def test_bvh_is_mirrored_into_unity_axes():
    skel, ref, clip = _load("bandai")
    node_rot, node_pos = bvh.forward_kinematics(clip)
    rot_u, pos_u = retarget.to_unity(node_rot, node_pos, skel.unit_scale)
    np.testing.assert_allclose(pos_u[..., 0], -node_pos[..., 0] * 0.01)
    q = R.from_matrix(node_rot[3, 5])
    qu = R.from_matrix(rot_u[3, 5])
    np.testing.assert_allclose(np.abs(R.dot(qu, q * np.array([1.0, -1.0, -1.0, 1.0]))), 1.0, atol=1e-12)


@have_data
def test_resample_to_60_fps_and_floor_at_zero():
    skel, ref, clip = _load("bandai", frames=61)  # 30 fps, 2 s
    m = retarget.retarget(clip, skel, ref, 30.0)
    assert m.num_frames == 121 and m.fps == 60.0
    pos = m.joints()
    assert abs(pos[..., 1].min()) < 1e-9
    # even frames are the source frames, odd ones lie between their neighbours
    offsets, local, root, _ = retarget.retarget_frames(clip, skel, ref)
    np.testing.assert_allclose(np.abs(R.dot(m.local_rot[::2], local)), 1.0, atol=1e-9)
    shift = m.root[0] - root[0]
    np.testing.assert_allclose(m.root[::2] - shift, root, atol=1e-9)
    np.testing.assert_allclose(m.root[1::2] - shift, 0.5 * (root[:-1] + root[1:]), atol=1e-9)
    # 120 fps down to 60: every other frame
    q, p = retarget.resample(local[:9], root[:9], 120.0)
    assert q.shape[0] == 5
    np.testing.assert_allclose(p, root[:9:2], atol=1e-12)


def _random_motion(rs, frames, spread):
    """A random-walk motion on the default body, floor at 0."""
    offsets = body.default_offsets()
    local = R.from_rotvec(rs.normal(0, spread, (frames, 22, 3)))
    root = np.cumsum(rs.normal(0, 0.01, (frames, 3)), axis=0) + [0.0, 0.9, 0.0]
    return retarget.Motion(offsets, local, retarget.level_floor(offsets, local, root), 60.0)


def test_augmentation_keeps_directions_and_scales_lengths():
    rs = np.random.default_rng(0)
    m = _random_motion(rs, 50, 0.3)
    offsets = m.offsets
    heights = []
    for _ in range(20):
        a = augment.apply_body(m, augment.random_body(m.offsets, rs))
        heights.append(body.height(a.offsets))
        np.testing.assert_array_equal(a.local_rot, m.local_rot)
        for j in range(1, 22):  # bone directions unchanged, lengths positive multiples
            cos = a.offsets[j] @ offsets[j] / (np.linalg.norm(a.offsets[j]) * np.linalg.norm(offsets[j]))
            assert cos > 1 - 1e-12
        ratio = np.linalg.norm(a.offsets[1:], axis=-1) / np.linalg.norm(offsets[1:], axis=-1)
        overall = (body.height(a.offsets) - body.HEIGHT_MARGIN) / (body.height(offsets) - body.HEIGHT_MARGIN)
        assert np.all(ratio / overall > 0.9 * 0.9 - 1e-9) and np.all(ratio / overall < 1.1 * 1.1 + 1e-9)
        # left and right stay symmetric; root follows the leg ratio; floor re-levelled
        np.testing.assert_allclose(ratio[3], ratio[4])
        legr = augment.leg_length(a.offsets) / augment.leg_length(offsets)
        d_new, d_old = np.diff(a.root[:, [0, 2]], axis=0), np.diff(m.root[:, [0, 2]], axis=0)
        np.testing.assert_allclose(d_new, d_old * legr, atol=1e-12)
        assert abs(a.joints()[..., 1].min()) < 1e-9
    heights = np.array(heights)
    assert heights.min() >= 1.05 - 1e-9 and heights.max() <= 1.95 + 1e-9 and heights.std() > 0.1
    exact = augment.scaled_offsets(offsets, 1.5, {"legs": 1.1})
    assert abs(body.height(exact) - 1.5) < 1e-12


def test_spine_bend_stoops_the_torso_and_keeps_the_gaze_and_legs():
    rs = np.random.default_rng(4)
    m = _random_motion(rs, 30, 0.1)
    p0, g0 = m.fk()
    fwd = np.array([0.0, 0.0, 1.0])
    for deg in (30.0, -10.0):
        b = augment.bend_spine(m, deg)
        p1, g1 = b.fk()
        # head forward (+Z of the pelvis frame) and lower for a forward bend, the reverse for an extension
        rel0 = R.rotate(R.conj(g0[:, 0]), p0[:, 15] - p0[:, 0])
        rel1 = R.rotate(R.conj(g1[:, 0]), p1[:, 15] - p1[:, 0])
        if deg > 0:
            assert np.all(rel1[:, 2] - rel0[:, 2] > 0.1)
            assert np.mean(rel0[:, 1] - rel1[:, 1]) > 0.02
        else:
            assert np.all(rel1[:, 2] < rel0[:, 2] - 0.03)
        # the gaze turns back: head forward within a few degrees of the original
        c = np.sum(R.rotate(g0[:, 15], fwd) * R.rotate(g1[:, 15], fwd), axis=-1)
        assert np.degrees(np.arccos(np.clip(c, -1, 1))).max() < 8.0
        # legs and pelvis rotations untouched, floor at 0
        for j in (0, 1, 2, 4, 5, 7, 8, 10, 11):
            np.testing.assert_array_equal(b.local_rot[:, j], m.local_rot[:, j])
        assert abs(p1[..., 1].min()) < 1e-9
    # augment() bends about half of the variants: spine1's local rotation changes only then
    bent = sum(not np.array_equal(augment.augment(m, rs).local_rot[:, 3], m.local_rot[:, 3]) for _ in range(200))
    assert 70 < bent < 130


def test_wider_stance_moves_the_ankles_apart_by_the_closed_form_and_keeps_the_feet_and_torso(monkeypatch):
    offsets = body.default_offsets()
    still = R.identity((4, 22))
    m = retarget.Motion(offsets, still, retarget.level_floor(offsets, still, np.tile([0.0, 0.9, 0.0], (4, 1))), 60.0)
    p0, _ = m.fk()
    deg = 15.0
    p1, _ = augment.widen_stance(m, deg).fk()
    # a straight leg of length L (hip to ankle) swung by a about the hip: the ankle goes out by L sin a and up by
    # L (1 - cos a), and re-levelling the floor lowers the whole body by that much
    leg = np.linalg.norm(offsets[4]) + np.linalg.norm(offsets[7])
    a = np.radians(deg)
    np.testing.assert_allclose(p1[:, 7, 0], p0[:, 7, 0] - leg * np.sin(a), atol=1e-12)   # left is -X
    np.testing.assert_allclose(p1[:, 8, 0], p0[:, 8, 0] + leg * np.sin(a), atol=1e-12)
    np.testing.assert_allclose(p1[:, 15, 1], p0[:, 15, 1] - leg * (1 - np.cos(a)), atol=1e-12)

    rs = np.random.default_rng(5)
    m = _random_motion(rs, 30, 0.1)
    p0, g0 = m.fk()
    w = augment.widen_stance(m, 20.0)
    p1, g1 = w.fk()
    for j in (7, 8, 10, 11):   # ankles and feet keep their rotation relative to the pelvis
        rel0, rel1 = R.mul(R.conj(g0[:, 0]), g0[:, j]), R.mul(R.conj(g1[:, 0]), g1[:, j])
        np.testing.assert_allclose(np.abs(R.dot(rel0, rel1)), 1.0, atol=1e-9)
    for j in (0, 3, 4, 5, 6, 9, 12, 15, 16, 17, 18, 19, 20, 21):  # knees, pelvis and upper body untouched
        np.testing.assert_array_equal(w.local_rot[:, j], m.local_rot[:, j])
    wide0 = R.rotate(R.conj(g0[:, 0]), p0[:, 8] - p0[:, 7])[:, 0]   # right minus left ankle, pelvis frame
    wide1 = R.rotate(R.conj(g1[:, 0]), p1[:, 8] - p1[:, 7])[:, 0]
    assert np.all(wide1 - wide0 > 0.3)
    assert abs(p1[..., 1].min()) < 1e-9
    # off by default (it hurt the held-out styles): augment() then never touches the ankles; on, it widens
    # about that share of the variants
    def widened():
        return sum(not np.array_equal(augment.augment(m, rs).local_rot[:, 7], m.local_rot[:, 7]) for _ in range(200))
    assert augment.STANCE_PROBABILITY == 0.0 and widened() == 0
    monkeypatch.setattr(augment, "STANCE_PROBABILITY", 0.5)
    assert 70 < widened() < 130


@have_data
@pytest.mark.parametrize("name", sorted(CASES))
def test_committed_reference_pose_is_the_reference_clips_frame_and_retargets_identically(name):
    skel, ref, clip = _load(name, frames=60)
    assert skel.reference_pose == retarget.reference_pose_of_clip(ref, skel.reference_frame)
    a = retarget.retarget(clip, skel, ref)
    b = retarget.retarget(clip, skel)  # from the map's reference_pose alone
    for x, y in ((a.offsets, b.offsets), (a.local_rot, b.local_rot), (a.root, b.root)):
        np.testing.assert_array_equal(x, y)  # the same numbers through the same code: bit for bit


def test_a_map_without_reference_pose_is_a_clear_error(tmp_path):
    import json
    from egomdm_train.skeleton_map import skeleton_path
    d = json.load(open(skeleton_path("bandai"), encoding="utf-8"))
    del d["reference_pose"]
    p = tmp_path / "bare.json"
    p.write_text(json.dumps(d))
    skel = load_skeleton_map(str(p))
    assert skel.reference_pose is None
    clip = bvh.parse_bvh_text(_bandai_like_bvh(3))
    with pytest.raises(ValueError, match="has no reference pose.*--write-reference"):
        retarget.retarget(clip, skel)


def test_with_reference_pose_keeps_the_rest_of_the_map_text():
    from egomdm_train.skeleton_map import skeleton_path, with_reference_pose
    text = open(skeleton_path("bandai"), encoding="utf-8").read()
    pose = {"Hips": {"Zrotation": 0.1 + 0.2, "Xrotation": -1e-300, "Yrotation": 90.0}}
    out = with_reference_pose(text, pose)
    assert out.startswith(text[:text.index('"reference_pose"')])
    assert __import__("json").loads(out)["reference_pose"] == pose
    assert with_reference_pose(out, load_skeleton_map("bandai").reference_pose) == text


def _bandai_like_bvh(frames, frame_time=1 / 30):
    """A BVH on Bandai's joint names, written here (no dataset needed); see test_make_sessions for its use."""
    from bvh_fixtures import bandai_like_bvh
    return bandai_like_bvh(frames, frame_time)
