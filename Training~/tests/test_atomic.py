"""Writers never lose data (atomic.py): a writer that fails or is killed before its rename leaves the old file."""
import os
import signal
import subprocess
import sys
import textwrap

import pytest

from egomdm_train import atomic
from egomdm_train import golden_format as GF
from egomdm_train import golden_session as G
from egomdm_train import session as S

TRAINING = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))


def _others(folder, keep):
    return sorted(set(os.listdir(folder)) - {keep})


def test_a_failure_inside_the_write_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "report.json"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic.atomic_open(str(target), "w") as f:
            f.write("half of the new")
            raise RuntimeError("disk full")
    assert target.read_text() == "old" and _others(tmp_path, "report.json") == []
    atomic.write_text_atomic(str(target), "new")
    assert target.read_text() == "new" and _others(tmp_path, "report.json") == []


def test_a_golden_writer_failing_midway_leaves_the_committed_file(tmp_path, monkeypatch):
    GF.write_golden("g.txt", {"a": [1.5, 2.5], "b": [3.5]}, directory=str(tmp_path))
    before = (tmp_path / "g.txt").read_text()
    calls = []

    def failing(v):
        calls.append(v)
        if len(calls) == 3:
            raise ValueError("a value that cannot be written")
        return repr(float(v))
    monkeypatch.setattr(GF, "_fmt", failing)
    with pytest.raises(ValueError):
        GF.write_golden("g.txt", {"a": [9.0, 9.0], "b": [9.0]}, directory=str(tmp_path))
    assert (tmp_path / "g.txt").read_text() == before and _others(tmp_path, "g.txt") == []


def test_a_session_writer_failing_before_its_rename_leaves_the_old_recording(tmp_path, monkeypatch):
    path = str(tmp_path / "take.egosession")
    S.write_session(path, G.golden_session(8, 2))
    before = open(path, "rb").read()

    def no_rename(src, dst):
        raise OSError("power cut")
    monkeypatch.setattr(os, "replace", no_rename)
    with pytest.raises(OSError, match="power cut"):
        S.write_session(path, G.golden_session(30, 6))
    assert open(path, "rb").read() == before and _others(tmp_path, "take.egosession") == []


def test_a_session_writer_killed_midway_leaves_the_old_recording(tmp_path):
    """A real kill (SIGKILL: no cleanup runs) after the new bytes are written and before the rename."""
    path = tmp_path / "take.egosession"
    S.write_session(str(path), G.golden_session(8, 2))
    before = path.read_bytes()
    child = textwrap.dedent(f"""
        import os, signal, sys
        sys.path.insert(0, {TRAINING!r})
        from egomdm_train import golden_session as G, session as S
        os.replace = lambda src, dst: os.kill(os.getpid(), signal.SIGKILL)
        S.write_session({str(path)!r}, G.golden_session(300, 40))
    """)
    r = subprocess.run([sys.executable, "-c", child], capture_output=True, timeout=60)
    assert r.returncode == -signal.SIGKILL, r.stderr
    assert path.read_bytes() == before
    leftovers = _others(tmp_path, "take.egosession")  # the killed writer's temporary, beside it and hidden
    assert len(leftovers) == 1 and leftovers[0].startswith(".take.egosession.")
    assert S.read_session(str(path)).is_clean


def test_an_output_that_is_an_input_is_refused(tmp_path):
    src = tmp_path / "cache.npz"
    src.write_bytes(b"data")
    link = tmp_path / "link.npz"
    link.symlink_to(src)
    for out in (src, link, tmp_path / "." / "cache.npz"):
        with pytest.raises(atomic.SameFileError, match="also an input"):
            atomic.write_bytes_atomic(str(out), b"x", inputs=[str(src)])
    assert src.read_bytes() == b"data"
    atomic.write_bytes_atomic(str(tmp_path / "other.npz"), b"x", inputs=[str(src), None])


def test_the_written_file_gets_the_usual_permissions(tmp_path):
    old = os.umask(0o022)
    try:
        atomic.write_text_atomic(str(tmp_path / "a.txt"), "x")
    finally:
        os.umask(old)
    assert (os.stat(tmp_path / "a.txt").st_mode & 0o777) == 0o644


@pytest.mark.parametrize("command", ["coverage", "evaluate"])
def test_report_commands_refuse_to_write_their_json_over_an_input(tmp_path, capsys, command):
    import importlib
    cache = tmp_path / "cache.npz"
    cache.write_bytes(b"not read: refused first")
    args = ["--data", str(cache), "--json", str(cache)]
    if command == "evaluate":
        args += ["--model", str(tmp_path / "run")]
    with pytest.raises(SystemExit) as e:
        importlib.import_module("egomdm_train." + command).main(args)
    assert e.value.code == 2 and "also an input" in capsys.readouterr().err
    assert cache.read_bytes() == b"not read: refused first"
