"""make_sessions from BVH files alone (no dataset), and what it refuses (malformed BVH, an input as output)."""
import os

import numpy as np
import pytest

from bvh_fixtures import bandai_like_bvh
from test_bvh import MALFORMED, malformed_text
from egomdm_train import dataset, make_sessions
from egomdm_train import session as S


@pytest.fixture
def no_dataset(tmp_path, monkeypatch):
    """The shared mocap is not unpacked: the data path points at an empty folder."""
    empty = tmp_path / "no-data"
    empty.mkdir()
    monkeypatch.setattr(dataset, "DEFAULT_DATA_ROOT", str(empty))
    return empty


def _frames_at_60(frames, frame_time=0.0333333):
    return int(np.floor((frames - 1) * frame_time * 60 + 1e-6)) + 1


def _run(capsys, *args):
    rc = make_sessions.main(list(args))
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.mark.parametrize("skeleton", ["bandai", "auto"])
def test_a_bvh_converts_without_the_dataset(tmp_path, no_dataset, capsys, skeleton):
    bvh_path = tmp_path / "my.bvh"
    bvh_path.write_text(bandai_like_bvh(40))
    rc, out, err = _run(capsys, "--bvh", str(bvh_path), "--skeleton", skeleton, "--out", str(tmp_path / "out"))
    assert rc == 0, err
    r = S.read_session(str(tmp_path / "out" / "my.egosession"))
    assert r.is_clean and r.session.metadata.tag("dataset") == "bandai"
    # 40 frames of 0.0333333 s (Bandai's header) resampled to 60 fps; the devices follow the walking hips forward
    n = _frames_at_60(40)
    assert r.session.frame_count == n and len(r.session.samples) == 3 * n
    t, pos, _, _ = r.session.device_stream(0)
    assert pos[-1, 2] - pos[0, 2] > 0.3 and 1.0 < r.session.metadata.user_height < 2.2
    assert os.listdir(no_dataset) == []


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_bvh_stops_the_command_with_one_line_and_writes_nothing(tmp_path, no_dataset, capsys, case):
    good, bad = tmp_path / "good.bvh", tmp_path / "bad.bvh"
    good.write_text(bandai_like_bvh(10))
    bad.write_text(malformed_text(case))
    out_dir = tmp_path / "out"
    rc, out, err = _run(capsys, "--bvh", str(good), str(bad), "--skeleton", "bandai", "--out", str(out_dir))
    line = MALFORMED[case][2]
    assert rc == 2
    assert err.startswith(f"error: {bad}:{line}: ") and err.count("\n") == 1 and "Traceback" not in err, err
    assert not out_dir.exists() or os.listdir(out_dir) == []


@pytest.mark.parametrize("content", [b"", b"\x00\x01binary\xff", b"HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n"])
def test_empty_binary_and_cut_hierarchy_files_stop_the_command(tmp_path, no_dataset, capsys, content):
    bad = tmp_path / "bad.bvh"
    bad.write_bytes(content)
    rc, out, err = _run(capsys, "--bvh", str(bad), "--skeleton", "bandai", "--out", str(tmp_path / "out"))
    assert rc == 2 and err.startswith(f"error: {bad}") and err.count("\n") == 1, err
    assert not (tmp_path / "out").exists()


def test_a_cut_off_motion_is_converted_with_a_warning_naming_the_frames_kept(tmp_path, no_dataset, capsys):
    p = tmp_path / "cut.bvh"
    p.write_text(bandai_like_bvh(20, declared_frames=50))
    rc, out, err = _run(capsys, "--bvh", str(p), "--skeleton", "bandai", "--out", str(tmp_path / "out"))
    assert rc == 0 and "warning:" in err and "after 20 of 50 frames" in err and "20 frames kept" in err
    assert S.read_session(str(tmp_path / "out" / "cut.egosession")).session.frame_count == _frames_at_60(20)


def test_an_output_that_is_an_input_is_refused_and_the_input_kept(tmp_path, no_dataset, capsys):
    src = tmp_path / "take.egosession"  # a BVH named like the session it would become, in the output folder
    text = bandai_like_bvh(10)
    src.write_text(text)
    rc, out, err = _run(capsys, "--bvh", str(src), "--skeleton", "bandai", "--out", str(tmp_path))
    assert rc == 2 and "also an input" in err and str(src) in err
    assert src.read_text() == text


def test_a_bvh_of_another_skeleton_is_one_line(tmp_path, no_dataset, capsys):
    p = tmp_path / "bandai.bvh"
    p.write_text(bandai_like_bvh(5))
    rc, out, err = _run(capsys, "--bvh", str(p), "--skeleton", "cmu", "--out", str(tmp_path / "out"))
    assert rc == 2 and err.startswith(f"error: {p}: not a cmu skeleton") and err.count("\n") == 1, err
    assert not (tmp_path / "out").exists()
