import os
import subprocess
import sys

import numpy as np
import pytest

from egomdm_train import amass, body, dataset, retarget
from egomdm_train import rotations as R

# SMPL canonical axes (right-handed, Y up, body facing +Z, its left side at +X): Z-up world.
STAND_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # +90 degrees about X: Y -> Z


def _rot_z(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def smpl_like_rest(rs):
    """Rest offsets of an SMPL-like body in SMPL's axes: our default body with its left side at +X and
    every bone tilted by a few centimetres, as SMPL's are (so the alignment is not the identity)."""
    o = body.default_offsets() * np.array([-1.0, 1.0, 1.0])
    o[1:] += rs.normal(0.0, 0.02, (21, 3))
    o[0] = 0.0
    return o


def smpl_fk(rest, rotvecs, trans):
    """An independent SMPL-style FK (matrices, SMPL's tree): P_j = P_p + G_p o_j, G_j = G_p R_j."""
    f = rotvecs.shape[0]
    local = np.empty((f, 22, 3, 3))
    for j in range(22):
        ang = np.linalg.norm(rotvecs[:, j], axis=-1)
        ax = rotvecs[:, j] / np.maximum(ang, 1e-12)[:, None]
        k = np.zeros((f, 3, 3))
        k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -ax[:, 2], ax[:, 1], -ax[:, 0]
        k = k - np.swapaxes(k, 1, 2)
        local[:, j] = np.eye(3) + np.sin(ang)[:, None, None] * k + (1 - np.cos(ang))[:, None, None] * (k @ k)
    g = np.empty_like(local)
    p = np.empty((f, 22, 3))
    for j, par in enumerate(amass.SMPL_PARENTS):
        if par < 0:
            g[:, j], p[:, j] = local[:, j], trans
        else:
            g[:, j] = g[:, par] @ local[:, j]
            p[:, j] = p[:, par] + g[:, par] @ rest[j]
    return g, p


def make_motion(frames=90, seed=0, still=False):
    """(rotvecs [F,22,3], trans [F,3], joints [F,22,3]) in AMASS's Z-up world."""
    rs = np.random.default_rng(seed)
    rest = smpl_like_rest(rs)
    t = np.linspace(0.0, 1.0, frames)[:, None]
    rotvecs = np.zeros((frames, 22, 3))
    if not still:
        amp, phase = rs.normal(0.0, 0.35, (22, 3)), rs.uniform(0, 2 * np.pi, (22, 3))
        rotvecs = amp * np.sin(2 * np.pi * t[:, :, None] + phase)
    yaw = 0.7 + (0.0 if still else 1.5) * t[:, 0]
    root = np.stack([_rot_z(a) @ STAND_UP for a in yaw])  # the stand-up rotation is in AMASS's root_orient
    rotvecs[:, 0] = R.to_rotvec(R.from_matrix(root))
    trans = np.concatenate([0.8 * t, 0.3 * t ** 2, 0.95 + 0.05 * np.sin(6 * t)], axis=1)
    if still:
        trans = np.broadcast_to([0.1, 0.2, 0.95], (frames, 3)).copy()
    _, joints = smpl_fk(rest, rotvecs, trans)
    return rotvecs, trans, joints


def write(path, rotvecs, trans, joints, fps=60.0, **extra):
    poses = np.concatenate([rotvecs.reshape(len(rotvecs), 66), np.zeros((len(rotvecs), 90))], axis=1)  # SMPL-H
    np.savez(path, poses=poses, trans=trans, joints=joints, mocap_framerate=np.array(fps),
             betas=np.zeros(16), **extra)
    return path


def unity(p):
    """AMASS Z-up right-handed to Unity, written out by hand: (x, y, z) -> (-x, z, -y)."""
    return np.stack([-p[..., 0], p[..., 2], -p[..., 1]], axis=-1)


def test_fk_reproduces_the_joints_and_floor_is_zero(tmp_path):
    rotvecs, trans, joints = make_motion()
    clip = amass.load_amass_clip(write(str(tmp_path / "a.npz"), rotvecs, trans, joints), up="z")
    offsets, local, root, src = amass.retarget_frames(clip)
    np.testing.assert_allclose(src, unity(joints), atol=1e-12)
    pos, _ = body.fk(offsets, root, local)
    err = np.linalg.norm(pos - unity(joints), axis=-1)
    assert err.max() < 1e-3, err.max()
    for j in range(1, 22):  # main children along the table's rest directions
        d = body.rest_direction_of_child(j)
        if d is not None:
            np.testing.assert_allclose(np.cross(offsets[j], d), 0.0, atol=1e-12)
            assert offsets[j] @ d > 0.0
    m = amass.retarget_amass(clip)  # 60 fps source: same frames, shifted onto the floor
    assert m.num_frames == 90 and m.fps == 60.0
    mp = m.joints()
    assert abs(mp[..., 1].min()) < 1e-9
    shift = mp[0, 0] - unity(joints)[0, 0]
    assert abs(shift[0]) < 1e-9 and abs(shift[2]) < 1e-9
    assert np.abs(mp - shift - unity(joints)).max() < 1e-3


def test_rest_pose_becomes_our_t_pose_facing_forward(tmp_path):
    rotvecs, trans, joints = make_motion(frames=10, still=True)
    rotvecs[:, 0] = R.to_rotvec(R.from_matrix(STAND_UP))  # facing AMASS's -Y, i.e. Unity's +Z
    _, joints = smpl_fk(smpl_like_rest(np.random.default_rng(0)), rotvecs, trans)
    clip = amass.load_amass_clip(write(str(tmp_path / "rest.npz"), rotvecs, trans, joints))
    offsets, local, root, pos = amass.retarget_frames(clip)
    _, glob = body.fk(offsets, root, local)
    # Unity's axes: left hip at -X, head up, facing +Z
    assert pos[0, 1, 0] < pos[0, 2, 0] and pos[0, 15, 1] > pos[0, 0, 1] > pos[0, 10, 1]
    np.testing.assert_allclose(retarget.body_forward(pos[0]), [0.0, 0.0, 1.0], atol=0.2)
    fwd = retarget.body_forward(pos[0])
    for j in range(22):
        c = body.MAIN_CHILD[j]
        if c < 0:
            continue
        axis = R.rotate(glob[0, j], body.REST_DIRECTION[j])  # primary axis toward the main child
        d = pos[0, c] - pos[0, j]
        assert axis @ d / np.linalg.norm(d) > 1 - 1e-9, j
        # secondary axis: the hint (forward, +Y for the ankles) made perpendicular to the bone
        e_a = d / np.linalg.norm(d)
        h = np.array([0.0, 1.0, 0.0]) if j in (7, 8) else fwd
        h = h - (h @ e_a) * e_a
        hint = R.rotate(glob[0, j], body.FRAME_HINT[j])
        assert hint @ h / np.linalg.norm(h) > 1 - 1e-9, j
    # our pelvis frame at SMPL's rest is close to the identity (SMPL's bones are tilted a little only)
    assert R.angle_between(glob[0, 0], R.IDENTITY) < 0.35


def test_our_own_motion_round_trips_exactly(tmp_path):
    """A motion on our body written as SMPL arrays (our T-pose is then SMPL's rest pose, so every A_j is
    the identity) comes back with the same local rotations, offsets and joints."""
    rs = np.random.default_rng(5)
    offsets = body.default_offsets()
    local = R.from_rotvec(rs.normal(0.0, 0.4, (30, 22, 3)))
    root = np.cumsum(rs.normal(0.0, 0.01, (30, 3)), axis=0) + [0.3, 0.9, -0.2]
    pos, _ = body.fk(offsets, root, local)
    s = np.diag([-1.0, 1.0, 1.0])
    m = s @ R.to_matrix(local) @ s  # Unity to SMPL's right-handed axes
    m[:, 0] = STAND_UP @ m[:, 0]
    rotvecs = R.to_rotvec(R.from_matrix(m))
    joints = np.einsum("ab,fjb->fja", STAND_UP @ s, pos)
    path = str(tmp_path / "own.npz")
    np.savez(path, rotations=rotvecs, joints=joints, fps=np.array(60.0))
    o2, l2, r2, _ = amass.retarget_frames(amass.load_amass_clip(path))
    np.testing.assert_allclose(o2, offsets, atol=1e-12)
    np.testing.assert_allclose(np.abs(R.dot(l2, local)), 1.0, atol=1e-9)
    np.testing.assert_allclose(r2, root, atol=1e-12)


def test_y_up_file_and_joints_without_trans_give_the_same_motion(tmp_path):
    rotvecs, trans, joints = make_motion(frames=40, seed=3)
    ref = amass.retarget_amass(amass.load_amass_clip(write(str(tmp_path / "z.npz"), rotvecs, trans, joints)))
    down = STAND_UP.T  # the same motion in a right-handed Y-up world
    rv = rotvecs.copy()
    rv[:, 0] = R.to_rotvec(R.from_matrix(down @ R.to_matrix(R.from_rotvec(rotvecs[:, 0]))))
    y_path = write(str(tmp_path / "y.npz"), rv, trans @ down.T, joints @ down.T)
    m_y = amass.retarget_amass(amass.load_amass_clip(y_path, up="y"))
    np.testing.assert_allclose(m_y.joints(), ref.joints(), atol=1e-9)
    # joints computed without trans (pelvis still) get trans added
    rel = joints - trans[:, None, :]
    m_rel = amass.retarget_amass(amass.load_amass_clip(write(str(tmp_path / "r.npz"), rotvecs, trans, rel)))
    np.testing.assert_allclose(m_rel.joints(), ref.joints(), atol=1e-9)
    # 120 fps source: half the frames at 60
    m_120 = amass.retarget_amass(amass.load_amass_clip(write(str(tmp_path / "f.npz"), rotvecs, trans, joints, fps=120.0)))
    assert m_120.num_frames == 20


def test_bad_files_are_refused_with_a_reason(tmp_path):
    rotvecs, trans, joints = make_motion(frames=5)
    p = str(tmp_path / "real_amass.npz")
    np.savez(p, poses=rotvecs.reshape(5, 66), trans=trans, betas=np.zeros(10), mocap_framerate=np.array(120.0))
    with pytest.raises(ValueError, match="SMPL body model"):
        amass.load_amass_clip(p)
    np.savez(p, rotations=rotvecs[:4], joints=joints, fps=np.array(30.0))
    with pytest.raises(ValueError, match="frame counts"):
        amass.load_amass_clip(p)
    np.savez(p, rotations=rotvecs, joints=joints)
    with pytest.raises(ValueError, match="fps"):
        amass.load_amass_clip(p)
    with pytest.raises(ValueError, match="up axis"):
        amass.world_to_unity("x")


def test_dataset_build_with_amass(tmp_path):
    src = tmp_path / "amass" / "SubsetA" / "01"
    src.mkdir(parents=True)
    for i in range(2):
        write(str(src / f"clip{i}_poses.npz"), *make_motion(frames=80, seed=10 + i))
    (tmp_path / "amass" / "broken.npz").write_bytes(b"not a zip")
    out = tmp_path / "cache.npz"
    root = os.path.join(os.path.dirname(__file__), "..")
    r = subprocess.run([sys.executable, "-m", "egomdm_train.dataset", "build", "--out", str(out),
                        "--data-root", str(tmp_path / "no-bvh"), "--amass", str(tmp_path / "amass"),
                        "--amass-up", "z", "--amass-heldout", "*/clip1_*", "--variants", "1", "--limit", "3"],
                       cwd=root, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    d = dataset.load(str(out))
    names = list(d["clip_name"])
    assert set(names) == {"SubsetA/01/clip0_poses", "SubsetA/01/clip1_poses"}
    split = dict(zip(names, d["clip_split"]))
    assert split["SubsetA/01/clip1_poses"] == dataset.SPLIT_HELDOUT
    assert split["SubsetA/01/clip0_poses"] in (dataset.SPLIT_TRAIN, dataset.SPLIT_RANDOM_VAL)
    assert names.count("SubsetA/01/clip1_poses") == 1  # held-out: no body variants
    assert all(ds == "amass" for ds in d["clip_dataset"]) and set(d["clip_style"]) == {"SubsetA"}
    meta = d["meta"]
    assert "AMASS" in meta["sources"]["amass"]["licence"] and len(meta["failed"]) == 1
    assert meta["amass"]["up"] == "z"
    for e in range(len(names)):
        s, n = d["clip_start"][e], d["clip_len"][e]
        assert n == 80 and d["x"][s:s + n].shape == (80, 125) and np.all(np.isfinite(d["cond"][s:s + n]))
        pos, _ = body.fk(d["clip_body"][e].astype(np.float64), d["root"][s:s + n], d["local_rot"][s:s + n])
        assert abs(pos[..., 1].min()) < 1e-4
