"""Writes Tests/Golden/session/: ``python_written.egosession`` (a session written by the Python writer, read
by the C# reader) and ``damage.txt`` (damaged copies of it and what the Python reader finds in them, which the
C# reader must find too). The golden session's values are dyadic, exact in float32 on both sides; it mirrors
Tests/Editor/Core/Session/SessionTestData.cs.

    python3 -m egomdm_train.golden_session [--out DIR]
"""
from __future__ import annotations

import argparse
import os

import numpy as np

from .golden_format import GOLDEN_DIR, write_golden as write_text
from .session import (BODY_DTYPE, DAMAGE_KINDS, MAX_ABS_POSITION, MAX_ABS_TIMESTAMP, NUM_JOINTS, SAMPLE_DTYPE,
                      DeviceInfo, Session, SessionFormatError, SessionMetadata, make_frames, make_samples, read_bytes,
                      to_bytes, write_session)

GOLDEN_SAMPLES_PER_CHUNK, GOLDEN_FRAMES_PER_CHUNK = 4, 2
PYTHON_GOLDEN_NAME = "python_written.egosession"
CSHARP_LIVE_NAME = "csharp_live.egosession"


def golden_metadata() -> SessionMetadata:
    """Mirrors Tests/Editor/Core/Session/SessionTestData.cs: dyadic values, exact in float32 on both sides."""
    m = SessionMetadata.for_head_and_controllers(72.0)
    m.devices[0] = DeviceInfo("HMD \u00f6", 72.0)
    m.creation_time_unix = 1700000000.5
    m.user_height = 1.75
    m.body_frame_rate = 60.0
    j = np.arange(NUM_JOINTS)  # integers, so that -0 stays +0.0 as in the C# formulas
    m.rest_offsets = np.stack([j / 32, -j / 64, 0 * j], axis=1).astype(np.float32)
    m.model_hash = "sha256:00ff"
    m.tags = [("subject", "golden"), ("note", "Gr\u00fc\u00dfe \u2713")]
    return m


def golden_sample(i: int) -> np.ndarray:
    rot = (0.0, 0.0, 0.0, 1.0) if i % 2 == 0 else (0.5, -0.5, 0.5, 0.5)
    return make_samples(i % 3, i / 64.0, (i / 8, 1 + i / 16, -i / 32), rot, i % 4 != 3)


def golden_frame(f: int) -> np.ndarray:
    j = np.arange(NUM_JOINTS)  # integers, so that -0 stays +0.0 as in the C# formulas
    joints = np.stack([j / 16, f / 2 + j / 32, -j / 64], axis=1)
    rot = np.where(((j + f) % 2 == 0)[:, None], [0.0, 0.0, 0.0, 1.0], [0.5, 0.5, -0.5, 0.5])
    return make_frames(f / 60.0, (f / 4, 0.875, f / 8), joints, rot)


def golden_session(sample_count: int = 10, frame_count: int = 3) -> Session:
    samples = np.concatenate([golden_sample(i) for i in range(sample_count)]) if sample_count else np.zeros(0, SAMPLE_DTYPE)
    frames = np.concatenate([golden_frame(f) for f in range(frame_count)]) if frame_count else np.zeros(0, BODY_DTYPE)
    return Session(golden_metadata(), samples, frames)


DAMAGE_GOLDEN_NAME = "damage.txt"
DAMAGE_CASES = 60


def damage_cases(data: bytes, count: int = DAMAGE_CASES, seed: int = 11):
    """Deterministic damaged variants of ``data``: (cut length or -1, [(position, xor mask), ...]).

    Cases cycle through a truncation, one to three bit flips, and an overwritten run of up to 24 bytes.
    """
    rng = np.random.default_rng(seed)
    cases = []
    for k in range(count):
        mode = k % 3
        if mode == 0:
            cases.append((int(rng.integers(0, len(data))), []))
        elif mode == 1:
            bits = rng.integers(0, len(data) * 8, int(rng.integers(1, 4)))
            cases.append((-1, [(int(b) >> 3, 1 << (int(b) & 7)) for b in bits]))
        else:
            n = int(rng.integers(1, 25))
            at = int(rng.integers(0, len(data) - n))
            masks = rng.integers(1, 256, n)
            cases.append((-1, [(at + i, int(m)) for i, m in enumerate(masks)]))
    return cases


def _just_beyond32(bound: float) -> np.float32:
    return np.nextafter(np.float32(bound), np.float32(np.inf))


def bounds_sessions():
    """Golden sessions with values on and just beyond the physical bounds (session-format.md): a record on a
    bound is kept, one a float step beyond is dropped as InvalidValues. Same layout as the golden file, so each
    is written to damage.txt as byte flips of it (the re-written CRCs included)."""
    t_max, p_max = MAX_ABS_TIMESTAMP, np.float32(MAX_ABS_POSITION)
    cases = []
    s = golden_session()  # timestamps: on the bounds (kept), a double step beyond (dropped)
    s.samples["t"][1] = t_max
    s.samples["t"][2] = np.nextafter(t_max, np.inf)
    s.samples["t"][5] = -t_max
    s.samples["t"][6] = np.nextafter(-t_max, -np.inf)
    s.samples["t"][9] = 1e300
    cases.append(s)
    s = golden_session()  # positions: on the bounds (kept), a float32 step beyond (dropped), NaN beside a huge value (repaired)
    s.samples["pos"][0] = (p_max, -p_max, 0)
    s.samples["pos"][3] = (0, _just_beyond32(p_max), 0)
    s.samples["pos"][4] = (np.nan, 1e30, 0)
    s.samples["pos"][7] = (0, 0, -_just_beyond32(p_max))
    s.samples["rot"][6] = (1e30, 0, 0, 1)  # rotations need only be finite
    s.samples["t"][8] = np.inf  # non-finite and out of bounds in one chunk: both counted
    s.samples["pos"][9] = (-2e4, 0, 0)
    cases.append(s)
    s = golden_session()  # body frames: a joint on the bound (kept), a joint, a root and a time beyond (dropped)
    s.frames["joints"][0, 5] = (0, 0, p_max)
    s.frames["joints"][1, 7] = (0, -_just_beyond32(p_max), 0)
    s.frames["t"][2] = np.nextafter(t_max, np.inf)
    cases.append(s)
    s = golden_session()
    s.frames["t"][0] = -t_max
    s.frames["root"][1] = (_just_beyond32(p_max), 0.875, 0)
    s.frames["local_rot"][2, 3] = (0, 0, 1e30, 1)
    cases.append(s)
    return cases


def as_flips(clean: bytes, variant: bytes):
    """``variant`` (as long as ``clean``) as the (position, xor mask) pairs that turn ``clean`` into it."""
    assert len(variant) == len(clean)
    a, b = np.frombuffer(clean, np.uint8), np.frombuffer(variant, np.uint8)
    at = np.flatnonzero(a != b)
    return [(int(i), int(a[i] ^ b[i])) for i in at]


def apply_damage(data: bytes, cut: int, xors) -> bytes:
    b = bytearray(data if cut < 0 else data[:cut])
    for pos, mask in xors:
        b[pos] ^= mask
    return bytes(b)


def write_golden(directory: str) -> str:
    """The Python-written session and the expected findings for damaged copies of it (checked by the C# reader)."""
    os.makedirs(directory, exist_ok=True)
    path = os.path.join(directory, PYTHON_GOLDEN_NAME)
    write_session(path, golden_session(), GOLDEN_SAMPLES_PER_CHUNK, GOLDEN_FRAMES_PER_CHUNK)
    with open(path, "rb") as f:
        data = f.read()
    entries = {}
    cases = damage_cases(data)
    bounds = [(-1, as_flips(data, to_bytes(b, GOLDEN_SAMPLES_PER_CHUNK, GOLDEN_FRAMES_PER_CHUNK))) for b in bounds_sessions()]
    entries["bounds_cases"] = list(range(len(cases), len(cases) + len(bounds)))
    for k, (cut, xors) in enumerate(cases + bounds):
        entries[f"case{k}_cut"] = [cut]
        entries[f"case{k}_xor"] = [v for pair in xors for v in pair] or [-1]
        try:
            r = read_bytes(apply_damage(data, cut, xors))
        except SessionFormatError:
            entries[f"case{k}_refused"] = [1]
            continue
        entries[f"case{k}_damage"] = [v for d in r.damage
                                      for v in (DAMAGE_KINDS.index(d.kind), d.offset, d.length, d.sequence)] or [-1]
        entries[f"case{k}_lost"] = [v for d in r.damage
                                    for v in (int.from_bytes(d.chunk_type, "little") if d.chunk_type else 0,
                                              d.lost_samples, d.lost_frames)] or [-1]
        entries[f"case{k}_when"] = [v for d in r.damage for t in (d.lost_from, d.lost_to)
                                    for v in ((0, 0.0) if np.isnan(t) else (1, t))] or [-1]
        entries[f"case{k}_counts"] = [len(r.session.samples), r.session.frame_count, len(r.chunks)]
    write_text(DAMAGE_GOLDEN_NAME, entries, directory=directory,
               header=f"Damaged copies of {PYTHON_GOLDEN_NAME} and what the Python reader finds in them "
                      "(egomdm_train.golden_session).\n"
                      "cut: file length kept (-1 = all); xor: position, mask pairs (-1 = none); "
                      "damage: (kind index in SessionDamageKind order, offset, length, sequence) per finding "
                      "(-1 = none); lost: (chunk type as u32 or 0, samples lost, frames lost; -1 = unknown) per "
                      "finding; when: (1, time or 0, 0) for the loss's start and end per finding (0 0 = open or "
                      "untimed); counts: samples, frames, intact chunks; refused: not a session.\n"
                      "bounds_cases: the cases with values on and beyond the physical bounds (bounds_sessions).")
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="egomdm_train.golden_session", description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=os.path.join(GOLDEN_DIR, "session"), help="folder (default Tests/Golden/session)")
    a = ap.parse_args(argv)
    print(write_golden(a.out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
