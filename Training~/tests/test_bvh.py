import os

import numpy as np
import pytest

from egomdm_train import bvh
from egomdm_train import rotations as R

DATA = os.path.join(os.path.dirname(__file__), "..", "..", "data", "mocap")
BANDAI = os.path.join(DATA, "bandai", "data", "dataset-2_walk_normal_001.bvh")
CMU = os.path.join(DATA, "cmu", "train_data_bvh", "standard.bvh")

# Root with position channels, a joint whose channel order differs and whose own position channels replace
# its OFFSET, and an End Site.
SYNTHETIC = """HIERARCHY
ROOT Root
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation
  JOINT Arm
  {
    OFFSET 100 100 100
    CHANNELS 6 Xrotation Zposition Yrotation Xposition Yposition Zrotation
    End Site
    {
      OFFSET 0 0 5
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.5
10 20 30 90 0 0   0 0 0 0 0 0
0 0 0 30 40 50   15 3 25 1 2 35
"""


def _axis_q(axis, deg):
    e = np.zeros(3)
    e["XYZ".index(axis)] = 1.0
    return R.from_axis_angle(e, np.radians(deg))


def test_synthetic_channels_offsets_and_end_site():
    clip = bvh.parse_bvh_text(SYNTHETIC)
    assert clip.names() == ["Root", "Arm", "Arm_end"]
    assert clip.joints[2].is_end_site and clip.joints[2].parent == 1
    assert clip.num_frames == 2 and clip.fps == pytest.approx(2.0)
    rot, pos = bvh.forward_kinematics(clip)
    # Frame 1 by hand with quaternions (an independent composition of the listed order).
    q_root = R.mul(R.mul(_axis_q("Y", 30), _axis_q("X", 40)), _axis_q("Z", 50))
    q_arm = R.mul(R.mul(_axis_q("X", 15), _axis_q("Y", 25)), _axis_q("Z", 35))
    p_root = np.array([0.0, 0.0, 0.0])  # root position channels replace the root's OFFSET
    p_arm = p_root + R.rotate(q_root, np.array([1.0, 2.0, 3.0]))  # Xposition=1, Yposition=2, Zposition=3
    p_end = p_arm + R.rotate(R.mul(q_root, q_arm), np.array([0.0, 0.0, 5.0]))
    np.testing.assert_allclose(pos[1, 0], p_root, atol=1e-12)
    np.testing.assert_allclose(pos[1, 1], p_arm, atol=1e-12)
    np.testing.assert_allclose(pos[1, 2], p_end, atol=1e-12)
    np.testing.assert_allclose(rot[1, 1], R.to_matrix(R.mul(q_root, q_arm)), atol=1e-12)
    # Frame 0: a quarter turn about Y takes the root's local +Z to +X.
    np.testing.assert_allclose(rot[0, 0] @ np.array([0.0, 0.0, 1.0]), [1.0, 0.0, 0.0], atol=1e-12)
    np.testing.assert_allclose(pos[0, 0], [10.0, 20.0, 30.0])


def test_truncated_motion_and_non_finite_values_do_not_crash():
    text = SYNTHETIC.replace("0 0 0 30 40 50   15 3 25 1 2 35", "0 0 nan 30 40 50   15 3 25")
    clip = bvh.parse_bvh_text(text)
    assert clip.num_frames == 1  # the incomplete last row is dropped
    assert np.all(np.isfinite(clip.motion))


@pytest.mark.skipif(not os.path.exists(BANDAI), reason="mocap not unpacked")
def test_bandai_skeleton():
    clip = bvh.load_bvh(BANDAI)
    assert clip.fps == pytest.approx(30.0, rel=1e-4)
    assert len([j for j in clip.joints if not j.is_end_site]) == 22
    hips = clip.joints[clip.index("Hips")]
    assert hips.channels[3:] == ["Zrotation", "Xrotation", "Yrotation"]
    _, pos = bvh.forward_kinematics(clip)
    # The rest pose lies along +X; only FK with channels stands the actor up: head well above the toes.
    assert np.all(pos[:, clip.index("Head"), 1] - pos[:, clip.index("Toes_L"), 1] > 120.0)


@pytest.mark.skipif(not os.path.exists(CMU), reason="mocap not unpacked")
def test_cmu_skeleton():
    clip = bvh.load_bvh(CMU)
    assert clip.joints[0].name == "hip"
    assert clip.joints[0].channels[3:] == ["Zrotation", "Yrotation", "Xrotation"]
    assert clip.joints[clip.index("abdomen")].channels == ["Zrotation", "Xrotation", "Yrotation"]
    assert "lFoot_end" in clip.names()
    _, pos = bvh.forward_kinematics(clip)
    # Frame 0 is the T-pose: hands level with the shoulders, far apart.
    l, r = pos[0, clip.index("lHand")], pos[0, clip.index("rHand")]
    assert abs(l[1] - pos[0, clip.index("lShldr"), 1]) < 5.0
    assert np.linalg.norm(l - r) > 120.0
