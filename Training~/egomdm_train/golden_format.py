"""Writer and reader of the golden-vector text files shared with the C# tests (Tests/Golden).

Format, one entry a line: ``key: v0 v1 v2 ...`` with round-trip decimal numbers; ``#`` starts a comment.
The C# side is Tests/Editor/Core/Support/GoldenFile.cs.
"""
from __future__ import annotations

import argparse
import os
from typing import Dict, Iterable, Mapping, Sequence

import numpy as np

GOLDEN_DIR = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "Tests", "Golden"))


def _fmt(v) -> str:
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    return repr(float(v))


def write_golden(name: str, entries: Mapping[str, Iterable], header: str = "", directory: str = GOLDEN_DIR) -> str:
    """Writes ``entries`` (key -> numbers) to ``directory/name``; returns the path."""
    from .atomic import atomic_open
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, name)
    with atomic_open(path, "w", encoding="utf-8", newline="\n") as f:  # a failed run leaves the old file whole
        for line in header.splitlines():
            f.write("# " + line + "\n")
        for key, values in entries.items():
            if ":" in key or " " in key:
                raise ValueError(f"golden key {key!r} may not contain ':' or spaces")
            flat = np.asarray(values, dtype=np.float64).reshape(-1) if not isinstance(values, (int, float)) else [values]
            if isinstance(values, np.ndarray) and np.issubdtype(values.dtype, np.integer):
                flat = values.reshape(-1).tolist()
            f.write(key + ": " + " ".join(_fmt(v) for v in flat) + "\n")
    return path


def read_golden(path: str) -> Dict[str, np.ndarray]:
    out: Dict[str, np.ndarray] = {}
    with open(path, encoding="utf-8") as f:
        for n, raw in enumerate(f, 1):
            line = raw.strip()
            if not line or line.startswith("#"):
                continue
            key, sep, rest = line.partition(":")
            if not sep:
                raise ValueError(f"{path}:{n}: expected 'key: values'")
            out[key.strip()] = np.array([float(t) for t in rest.split()], dtype=np.float64)
    return out


def assert_matches_committed(name: str, fresh_dir: str, rtol: float, exact: Sequence[str] = (),
                             committed_dir: str = GOLDEN_DIR) -> Dict[str, np.ndarray]:
    """Asserts that ``fresh_dir/name`` (just regenerated) has the committed file's keys and values, so a stale
    golden file fails its test; returns the fresh entries.

    Keys starting with a prefix in ``exact`` (integers, masks, counts: defined bit for bit) must be equal; every
    other key is compared to ``rtol`` of its own scale (the largest magnitude in the committed entry), because
    numpy's vectorised maths differs from one CPU's SIMD code path to another's by an ulp or so, and a float32
    rounding of an input may then flip."""
    committed_path = os.path.join(committed_dir, name)
    assert os.path.exists(committed_path), f"{committed_path} is missing: regenerate it"
    fresh, committed = read_golden(os.path.join(fresh_dir, name)), read_golden(committed_path)
    assert fresh.keys() == committed.keys(), f"{name}: keys differ, regenerate it"
    for k in fresh:
        assert fresh[k].shape == committed[k].shape, f"{name}:{k}: {fresh[k].shape} values, committed {committed[k].shape}"
        if any(k.startswith(p) for p in exact):
            np.testing.assert_array_equal(fresh[k], committed[k], err_msg=f"{name}:{k}")
        else:
            scale = float(np.max(np.abs(committed[k]))) if committed[k].size else 0.0
            np.testing.assert_allclose(fresh[k], committed[k], rtol=rtol, atol=rtol * scale, err_msg=f"{name}:{k}")
    return fresh


def run_writer(prog: str, description: str, write, argv=None) -> None:
    """The command line the golden writers share: ``--out DIR`` (default ``Tests/Golden``); prints the file written."""
    ap = argparse.ArgumentParser(prog=prog, description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=GOLDEN_DIR)
    a = ap.parse_args(argv)
    print(write(a.out))
