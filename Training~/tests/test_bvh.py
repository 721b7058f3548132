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


# Lines of SYNTHETIC: 5 the root's CHANNELS, 17 Frames, 18 Frame Time, 19 and 20 the motion rows.
ROW0, ROW1 = "10 20 30 90 0 0   0 0 0 0 0 0", "0 0 0 30 40 50   15 3 25 1 2 35"
MALFORMED = {
    # case: (replace this, with that, line named, words of the message)
    "row_with_a_value_too_many": (ROW0, ROW0 + " 7", 19, "13 values, the hierarchy declares 12 channels"),
    "row_with_a_value_too_few": (ROW0, ROW0[:-2], 19, "11 values, the hierarchy declares 12 channels"),
    "root_declares_3_channels_given_6": ("CHANNELS 6 Xposition Yposition Zposition Yrotation Xrotation Zrotation",
                                         "CHANNELS 3 Yrotation Xrotation Zrotation", 19, "12 values, the hierarchy declares 9"),
    "channels_count_below_the_names": ("CHANNELS 6 Xposition", "CHANNELS 3 Xposition", 5, "unexpected 'Yrotation'"),
    "unknown_channel_name": ("Yrotation Xrotation Zrotation", "Yrotation Wrotation Zrotation", 5, "channel names"),
    "frame_time_zero": ("Frame Time: 0.5", "Frame Time: 0", 18, "not a positive duration"),
    "frame_time_negative": ("Frame Time: 0.5", "Frame Time: -0.5", 18, "not a positive duration"),
    "frame_time_missing": ("Frame Time: 0.5\n", "", 18, "expected 'Frame Time:'"),
    "frames_not_a_number": ("Frames: 2", "Frames: two", 17, "'two' is not a number"),
    "more_rows_than_frames": ("Frames: 2", "Frames: 1", 20, "2 motion rows but 'Frames: 1'"),
    "non_numeric_value": (ROW1, ROW1.replace("40", "4O"), 20, "'4O' is not a number"),
    "non_finite_value": (ROW1, ROW1.replace("40", "nan"), 20, "not finite"),
    "non_numeric_offset": ("OFFSET 1 2 3", "OFFSET 1 two 3", 4, "'two' is not a number"),
    "truncated_hierarchy": ("  JOINT Arm", "__CUT__", 5, "hierarchy is cut off"),
    "unbalanced_braces": ("    }\n  }\n}\nMOTION", "    }\n  }\nMOTION", 15, "1 joint(s) still open"),
    "no_hierarchy_keyword": ("HIERARCHY\n", "", 1, "starts with HIERARCHY"),
}


def malformed_text(case):
    old, new, _, _ = MALFORMED[case]
    assert old in SYNTHETIC, case
    if new == "__CUT__":
        return SYNTHETIC[:SYNTHETIC.index(old)]
    return SYNTHETIC.replace(old, new, 1)


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_bvh_is_refused_naming_the_file_and_line(case):
    _, _, line, words = MALFORMED[case]
    with pytest.raises(bvh.BvhFormatError) as e:
        bvh.parse_bvh_text(malformed_text(case), "walk.bvh")
    assert e.value.line == line and str(e.value).startswith(f"walk.bvh:{line}: "), str(e.value)
    assert words in str(e.value)


@pytest.mark.parametrize("content,words", [(b"", "empty file"), (b" \n\t\n", "empty file"),
                                           (b"HIERARCHY\nROOT \x00\x01\x02", "binary data"),
                                           (bytes(range(256)) * 4, "binary data"),
                                           (b"HIERARCHY\nROOT Hips\n{\n\xff\xfe", "binary data")])
def test_empty_and_binary_files_are_refused(tmp_path, content, words):
    p = tmp_path / "x.bvh"
    p.write_bytes(content)
    with pytest.raises(bvh.BvhFormatError, match=words) as e:
        bvh.load_bvh(str(p))
    assert str(e.value).startswith(str(p))


def test_motion_cut_off_before_its_frames_count_keeps_the_whole_rows_with_a_warning():
    # The last row cut inside (as a file copy stopped midway) and the Frames count above the rows present.
    text = SYNTHETIC.replace("Frames: 2", "Frames: 5").replace(ROW1, ROW1[:12])
    clip = bvh.parse_bvh_text(text, "cut.bvh")
    assert clip.num_frames == 1
    np.testing.assert_array_equal(clip.motion[0], [float(v) for v in ROW0.split()])
    assert len(clip.warnings) == 2
    assert clip.warnings[0] == "cut.bvh:20: the last motion row is cut off (5 of 12 values): dropped"
    assert "ends after 1 of 5 frames" in clip.warnings[1] and "1 frames kept" in clip.warnings[1]
    # whole rows, Frames too high: kept, one warning
    clip = bvh.parse_bvh_text(SYNTHETIC.replace("Frames: 2", "Frames: 3"), "short.bvh")
    assert clip.num_frames == 2 and clip.warnings == ["short.bvh: the motion ends after 2 of 3 frames (file cut off?); 2 frames kept"]
    assert bvh.parse_bvh_text(SYNTHETIC).warnings == []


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
