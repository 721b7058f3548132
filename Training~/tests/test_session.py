"""Session format (Documentation~/session-format.md): CRC, round trips, damage findings, cross-language goldens."""
import os
import struct
import zlib

import numpy as np
import pytest

from egomdm_train import golden_session as G
from egomdm_train import session as S
from egomdm_train.golden_format import GOLDEN_DIR

SESSION_GOLDEN = os.path.join(GOLDEN_DIR, "session")


def _clean():
    data = S.to_bytes(G.golden_session(), G.GOLDEN_SAMPLES_PER_CHUNK, G.GOLDEN_FRAMES_PER_CHUNK)
    r = S.read_bytes(data)
    assert r.is_clean
    return data, r


def _assert_sessions_equal(a: S.Session, b: S.Session):
    ma, mb = a.metadata, b.metadata
    assert (ma.creation_time_unix, ma.user_height, ma.body_frame_rate, ma.model_hash, ma.tags) == \
           (mb.creation_time_unix, mb.user_height, mb.body_frame_rate, mb.model_hash, mb.tags)
    assert [(d.name, d.nominal_rate) for d in ma.devices] == [(d.name, d.nominal_rate) for d in mb.devices]
    assert (ma.rest_offsets is None) == (mb.rest_offsets is None)
    if ma.rest_offsets is not None:
        assert ma.rest_offsets.tobytes() == mb.rest_offsets.tobytes()
    assert a.samples.tobytes() == b.samples.tobytes()
    assert a.frames.tobytes() == b.frames.tobytes()


def test_crc_check_value_and_table_matches_zlib():
    assert S.crc32_table_driven(b"123456789") == 0xCBF43926
    assert S.crc32(b"123456789") == 0xCBF43926
    rng = np.random.default_rng(3)
    for n in (0, 1, 7, 64, 1000):
        data = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
        assert S.crc32_table_driven(data) == zlib.crc32(data)


def test_round_trip_is_exact():
    s = G.golden_session(50, 7)
    r = S.read_bytes(S.to_bytes(s, 8, 3))
    assert r.is_clean, r.damage
    _assert_sessions_equal(s, r.session)
    t, pos, rot, tracked = r.session.device_stream(1)
    assert len(t) == 17 and np.all(np.diff(t) > 0) and tracked.dtype == bool


def test_canonical_layout():
    data, r = _clean()
    assert [c.type for c in r.chunks] == [b"META", b"DEVS", b"DEVS", b"DEVS", b"BODY", b"BODY", b"END "]
    assert [c.sequence for c in r.chunks] == list(range(7))
    assert r.chunks[1].payload_length == 6 + 4 * 38 and r.chunks[5].payload_length == 6 + 636
    assert data[:12] == b"EGOSESS\x00\x01\x00\x00\x00"


def test_python_golden_is_current_and_clean():
    path = os.path.join(SESSION_GOLDEN, G.PYTHON_GOLDEN_NAME)
    with open(path, "rb") as f:
        committed = f.read()
    assert committed == S.to_bytes(G.golden_session(), G.GOLDEN_SAMPLES_PER_CHUNK, G.GOLDEN_FRAMES_PER_CHUNK)


def test_reads_the_csharp_written_crashed_recording():
    """Written by SessionTestData.CrashedLiveRecording (C#): interleaved live chunks, END cut by a 'crash'."""
    path = os.path.join(SESSION_GOLDEN, G.CSHARP_LIVE_NAME)
    with open(path, "rb") as f:
        data = f.read()
    r = S.read_bytes(data)
    assert r.kinds() == ["TruncatedChunk", "MissingEnd"]
    assert r.damage[0].sequence == 6 and r.damage[0].offset == len(data) - 18 and r.damage[0].length == 18
    assert [c.type for c in r.chunks] == [b"META", b"DEVS", b"BODY", b"DEVS", b"DEVS", b"BODY"]
    expected = G.golden_session(12, 4)
    _assert_sessions_equal(expected, r.session)
    # Re-writing what was recovered gives the canonical file of the same content, byte for byte.
    assert S.to_bytes(r.session, 4, 2) == S.to_bytes(expected, 4, 2)


def test_truncation_inside_a_chunk():
    data, clean = _clean()
    third = clean.chunks[3]
    r = S.read_bytes(data[:third.offset + 30])
    assert r.kinds() == ["TruncatedChunk", "MissingEnd"]
    d = r.damage[0]
    assert (d.offset, d.length, d.sequence) == (third.offset, 30, 3) and "DEVS #3" in d.message
    assert r.session.samples.tobytes() == G.golden_session().samples[:8].tobytes()


def test_flipped_bit_loses_one_chunk_only():
    data, clean = _clean()
    second = clean.chunks[2]
    b = bytearray(data)
    b[second.offset + 16 + 6 + 40] ^= 0x10
    r = S.read_bytes(bytes(b))
    assert r.kinds() == ["CrcMismatch", "CountMismatch"]
    assert (r.damage[0].offset, r.damage[0].length, r.damage[0].sequence) == (second.offset, 20 + second.payload_length, 2)
    keep = G.golden_session().samples[[0, 1, 2, 3, 8, 9]]
    assert r.session.samples.tobytes() == keep.tobytes() and r.session.frame_count == 3


def test_garbage_and_lost_metadata():
    data, clean = _clean()
    at = clean.chunks[2].offset
    r = S.read_bytes(data[:at] + bytes(range(0xA0, 0xAD)) + data[at:])
    assert r.kinds() == ["BadSync"] and (r.damage[0].offset, r.damage[0].length) == (at, 13)
    b = bytearray(data)
    b[clean.chunks[0].offset + 20] ^= 1
    r = S.read_bytes(bytes(b))
    assert r.kinds() == ["CrcMismatch", "MissingMetadata"]
    assert [d.name for d in r.session.metadata.devices] == ["head", "left", "right"]
    assert r.session.metadata.rest_offsets is None and len(r.session.samples) == 10


def test_non_finite_values_fall_back():
    s = G.golden_session(4, 2)
    s.samples["pos"][0, 0] = np.nan
    s.samples["rot"][1, 1] = np.inf
    s.samples["t"][2] = np.nan
    s.frames["joints"][1, 5, 1] = np.nan
    r = S.read_bytes(S.to_bytes(s))
    assert r.kinds() == ["InvalidValues", "InvalidValues"]
    out = r.session.samples
    assert len(out) == 3 and out["flags"][0] == 0 and np.all(out["pos"][0] == 0)
    assert np.all(out["rot"][1] == [0, 0, 0, 1]) and r.session.frame_count == 1
    assert np.isfinite(out["pos"]).all() and np.isfinite(out["rot"]).all()


def test_out_of_bounds_values_are_dropped_and_counted():
    """As SessionDamageTests.OutOfBoundsValuesAreDroppedAndCounted: beyond the bounds dropped, on them kept."""
    s = G.golden_session(10, 3)
    s.samples["pos"][1] = (0, 1e30, 0)
    s.samples["pos"][2] = (-1.5e4, 0, 0)
    s.samples["t"][3] = 1e8
    s.samples["t"][5] = -2e7
    s.samples["pos"][6] = (S.MAX_ABS_POSITION, -S.MAX_ABS_POSITION, 0)  # on the bounds: kept
    s.samples["t"][7] = S.MAX_ABS_TIMESTAMP
    s.frames["joints"][1, 5] = (0, 0, 2e4)
    s.frames["t"][2] = -1e9
    r = S.read_bytes(S.to_bytes(s, 4, 2))
    assert r.kinds() == ["InvalidValues"] * 4, r.damage
    assert all("out of bounds dropped" in d.message for d in r.damage)
    assert sum(d.lost_samples for d in r.damage) == 4 and sum(d.lost_frames for d in r.damage) == 2
    assert [d.chunk_type for d in r.damage] == [S.TYPE_DEVICES, S.TYPE_DEVICES, S.TYPE_BODY, S.TYPE_BODY]
    assert r.session.samples.tobytes() == s.samples[[0, 4, 6, 7, 8, 9]].tobytes()
    assert r.session.frames.tobytes() == s.frames[:1].tobytes()


def test_a_step_beyond_a_bound_is_dropped_and_nan_beside_a_huge_value_repaired():
    s = G.golden_session(4, 2)
    s.samples["t"][0] = np.nextafter(S.MAX_ABS_TIMESTAMP, np.inf)
    s.samples["pos"][1] = (0, 0, np.nextafter(np.float32(-S.MAX_ABS_POSITION), np.float32(-np.inf)))
    s.samples["pos"][2] = (np.nan, 1e30, 0)  # not finite, so repaired to the origin, not dropped
    s.samples["rot"][3] = (1e30, 0, 0, 1)  # rotations need only be finite
    s.frames["root"][1] = (0, np.nextafter(np.float32(S.MAX_ABS_POSITION), np.float32(np.inf)), 0)
    r = S.read_bytes(S.to_bytes(s))
    assert r.kinds() == ["InvalidValues", "InvalidValues"]
    d = r.damage[0]
    assert (d.lost_samples, d.lost_frames) == (2, 0) and "1 with non-finite position or rotation repaired" in d.message
    out = r.session.samples
    assert len(out) == 2 and np.all(out["pos"][0] == 0) and out["flags"][0] == 0 and out["rot"][1, 0] == np.float32(1e30)
    assert (r.damage[1].lost_samples, r.damage[1].lost_frames) == (0, 1) and r.session.frame_count == 1


def test_findings_say_what_was_lost_and_when():
    """As SessionDamageTests.FindingsSayWhatWasLostAndWhen."""
    data, clean = _clean()
    t = G.golden_session().samples["t"]
    b = bytearray(data)
    b[clean.chunks[2].offset + 16 + 6 + 40] ^= 0x10  # DEVS #2: samples 4..7
    r = S.read_bytes(bytes(b))
    crc, counts = r.damage
    assert (crc.kind, crc.chunk_type, crc.lost_samples, crc.lost_frames) == ("CrcMismatch", S.TYPE_DEVICES, 4, 0)
    assert (crc.lost_from, crc.lost_to) == (t[3], t[8])
    assert (counts.kind, counts.chunk_type, counts.lost_samples, counts.lost_frames) == ("CountMismatch", S.TYPE_END, 4, 0)
    assert np.isnan(counts.lost_from) and np.isnan(counts.lost_to)

    cut = S.read_bytes(bytes(b[:clean.chunks[5].offset + 100]))  # inside the second BODY chunk (frame 2)
    trunc, end = cut.damage[-2:]
    assert (trunc.kind, trunc.chunk_type, trunc.lost_frames) == ("TruncatedChunk", S.TYPE_BODY, 1)
    assert trunc.lost_from == G.golden_session().frames["t"][1] and np.isnan(trunc.lost_to)
    assert (end.kind, end.chunk_type, end.lost_samples) == ("MissingEnd", b"", -1) and end.lost_from == t[9]

    fresh = bytearray(data)
    fresh[clean.chunks[1].offset] ^= 0xFF  # no sync where DEVS #1 (samples 0..3) starts: nothing known of it
    g = S.read_bytes(bytes(fresh)).damage[0]
    assert (g.kind, g.chunk_type, g.lost_samples, g.lost_frames) == ("BadSync", b"", -1, -1)
    assert np.isnan(g.lost_from) and g.lost_to == t[4]


def test_unknown_chunk_skipped_and_versions():
    data, clean = _clean()
    parts = [data[:clean.chunks[1].offset], S.chunk(b"XTRA", 1, b"\x01\x02\x03")]
    for c in clean.chunks[1:]:
        payload = data[c.offset + 16:c.offset + 16 + c.payload_length]
        parts.append(S.chunk(c.type, c.sequence + 1, payload))
    r = S.read_bytes(b"".join(parts))
    assert r.is_clean and r.skipped_unknown_chunks == 1
    _assert_sessions_equal(clean.session, r.session)

    newer = bytearray(data)
    newer[10] = 3
    newer[12:16] = struct.pack("<I", S.crc32(bytes(newer[:12])))
    assert S.read_bytes(bytes(newer)).minor_version == 3
    major = bytearray(newer)
    major[8] = 2
    major[12:16] = struct.pack("<I", S.crc32(bytes(major[:12])))
    with pytest.raises(S.SessionFormatError, match="2.3"):
        S.read_bytes(bytes(major))
    with pytest.raises(S.SessionFormatError, match="not an .egosession"):
        S.read_bytes(b"HIERARCHY\nROOT Hips")


def test_seeded_fuzz_recovers_untouched_chunks():
    s = G.golden_session(60, 9)
    data = S.to_bytes(s, 7, 2)
    clean = S.read_bytes(data)
    spans, first_s, first_f = [], 0, 0
    for c in clean.chunks:
        n = (c.payload_length - 6) // (38 if c.type == b"DEVS" else 636) if c.type in (b"DEVS", b"BODY") else 0
        spans.append((c.offset, c.offset + 20 + c.payload_length, c.type, first_s if c.type == b"DEVS" else first_f, n))
        first_s += n if c.type == b"DEVS" else 0
        first_f += n if c.type == b"BODY" else 0
    rng = np.random.default_rng(20261213)
    for case in range(400):
        mode = case % 3
        b = bytearray(data)
        if mode == 0:
            cut = int(rng.integers(0, len(data)))
            b, touched = b[:cut], None
        elif mode == 1:
            bits = rng.integers(0, len(data) * 8, int(rng.integers(1, 4)))
            for bit in bits:
                b[bit >> 3] ^= 1 << (bit & 7)
            touched = set(int(x) >> 3 for x in bits)
        else:
            n = int(rng.integers(1, 65))
            at = int(rng.integers(0, len(data) - n))
            b[at:at + n] = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
            touched = set(range(at, at + n))
        if touched is not None:  # a flip undone by a second one, or a byte overwritten by itself, is no damage
            touched = {i for i in range(len(data)) if b[i] != data[i]}
        try:
            r = S.read_bytes(bytes(b))
        except S.SessionFormatError:
            assert len(b) < 8 or bytes(b[:8]) != data[:8]
            continue
        assert r.is_clean == (bytes(b) == data)
        got = {c.offset for c in r.chunks}
        want_samples, want_frames = [], 0
        for start, end, type_, first, n in spans:
            intact = end <= len(b) if touched is None else not any(start <= t < end for t in touched)
            if intact:
                assert start in got, (case, start)
                if type_ == b"DEVS":
                    want_samples.extend(range(first, first + n))
                elif type_ == b"BODY":
                    want_frames += n
        assert r.session.samples.tobytes() == s.samples[want_samples].tobytes(), case
        assert r.session.frame_count == want_frames


# ------------------------------------------------------------------------------------------ make_sessions

from egomdm_train import body, make_sessions  # noqa: E402
from egomdm_train import rotations as R  # noqa: E402


def _synthetic_cache(lengths=(90, 50, 70), splits=(1, 0, 1)):
    """The dataset cache's layout with a simple moving body (real FK, so joints agree with rotations)."""
    offsets = body.default_offsets()
    arrays = {k: [] for k in ("devices", "joints", "local_rot", "root")}
    for n in lengths:
        t = np.arange(n) / 60.0
        local = R.identity((n, 22))
        local[:, 18] = np.stack([0 * t, 0 * t, np.sin(t / 2), np.cos(t / 2)], axis=1)  # elbow bends about +Z
        root = np.stack([0.3 * t, 0.9 + 0.01 * np.sin(5 * t), 0.1 * t], axis=1)
        joints, glob = body.fk(offsets, root, local)
        dev = np.concatenate([joints[:, [15, 20, 21]], glob[:, [15, 20, 21]]], axis=2)
        arrays["devices"].append(dev)
        arrays["joints"].append(joints)
        arrays["local_rot"].append(local)
        arrays["root"].append(root)
    cache = {k: np.concatenate(v).astype(np.float32) for k, v in arrays.items()}
    cache.update(
        clip_start=np.cumsum((0,) + tuple(lengths[:-1])), clip_len=np.array(lengths), clip_split=np.array(splits, np.int8),
        clip_body=np.stack([offsets] * len(lengths)).astype(np.float32),
        clip_name=np.array(["dataset-2_walk_elderly_001", "salsa/01", "martial/05"]),
        clip_dataset=np.array(["bandai", "cmu", "cmu"]), clip_style=np.array(["elderly", "salsa", "martial"]),
        clip_action=np.array(["walk", "salsa", "martial"]), clip_variant=np.zeros(len(lengths), np.int32),
        meta={"sources": {"bandai": {"licence": "CC BY-NC 4.0"}, "cmu": {"licence": "CMU"}}})
    return cache


def test_sessions_from_cache_carry_the_clip_exactly():
    cache = _synthetic_cache()
    made = list(make_sessions.sessions_from_cache(cache, split=1))
    assert [stem for stem, _ in made] == ["dataset-2_walk_elderly_001", "martial_05"]
    stem, s = made[1]
    r = S.read_bytes(S.to_bytes(s))
    assert r.is_clean
    got = r.session
    start = int(cache["clip_start"][2])
    assert got.frame_count == 70 and len(got.samples) == 210
    np.testing.assert_array_equal(got.frames["joints"], cache["joints"][start:start + 70])
    np.testing.assert_array_equal(got.frames["local_rot"], cache["local_rot"][start:start + 70])
    t, pos, rot, tracked = got.device_stream(1)
    np.testing.assert_allclose(t, np.arange(70) / 60.0)
    np.testing.assert_array_equal(pos, cache["devices"][start:start + 70, 1, :3])
    assert tracked.all()
    m = got.metadata
    assert m.tag("clip") == "martial/05" and m.tag("licence") == "CMU" and m.tag("split") == "1"
    assert abs(m.user_height - body.height(cache["clip_body"][2])) < 1e-6
    np.testing.assert_array_equal(m.rest_offsets, cache["clip_body"][2])


def test_cache_limits_and_named_clips():
    cache = _synthetic_cache()
    made = list(make_sessions.sessions_from_cache(cache, split=None, max_seconds=1.0, max_total_seconds=2.0))
    assert [s.frame_count for _, s in made] == [60, 50, 10]
    named = list(make_sessions.sessions_from_cache(cache, split=1, names=["salsa/01"], start_seconds=0.5))
    assert len(named) == 1 and named[0][1].frame_count == 20 and named[0][1].metadata.tag("start_frame") == "30"


def test_device_rate_resampling_hits_the_frames_it_crosses():
    cache = _synthetic_cache()
    dev = cache["devices"][:90].astype(np.float64)
    rec = make_sessions.device_samples(dev, rate=30.0)
    assert len(rec) == 3 * 45
    head = rec[rec["device"] == 0]
    np.testing.assert_allclose(head["t"], np.arange(45) / 30.0)
    np.testing.assert_allclose(head["pos"], dev[::2, 0, :3], atol=1e-6)
    q = rec[rec["device"] == 1]["rot"][1]
    assert abs(abs(np.dot(q, dev[2, 1, 3:7])) - 1) < 1e-6
    r72 = make_sessions.device_samples(dev, rate=72.0)
    mid = r72[r72["device"] == 2]
    assert np.all(np.diff(mid["t"]) > 0) and mid["t"][-1] <= 89 / 60.0 + 1e-9
    np.testing.assert_allclose(np.linalg.norm(mid["rot"], axis=1), 1.0, atol=1e-6)


def test_cli_writes_readable_files(tmp_path):
    cache = _synthetic_cache()
    path = tmp_path / "cache.npz"
    np.savez(path, **{k: v for k, v in cache.items() if k != "meta"}, meta_json=np.array('{"sources": {}}'))
    out = tmp_path / "sessions"
    assert make_sessions.main(["--data", str(path), "--split", "heldout", "--out", str(out), "--max-seconds", "1"]) == 0
    files = sorted(os.listdir(out))
    assert files == ["dataset-2_walk_elderly_001.egosession", "martial_05.egosession"]
    r = S.read_session(str(out / files[0]))
    assert r.is_clean and r.session.frame_count == 60


BANDAI = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "data", "mocap", "bandai", "data"))


@pytest.mark.skipif(not os.path.isdir(BANDAI), reason="mocap not unpacked")
def test_bvh_path_through_retargeting():
    name = "dataset-2_wave-both-hands_youthful_001.bvh"
    path = os.path.join(BANDAI, name)
    if not os.path.exists(path):
        pytest.skip(name + " missing")
    (stem, s), = list(make_sessions.sessions_from_bvh([path], "auto", max_seconds=0.5))
    assert s.metadata.tag("dataset") == "bandai"
    assert s.frame_count == 30 and len(s.samples) == 90
    joints = s.frames["joints"].astype(np.float64)
    fk, _ = body.fk(s.metadata.rest_offsets.astype(np.float64), s.frames["root"], s.frames["local_rot"])
    np.testing.assert_allclose(fk, joints, atol=1e-4)
    # The HMD sits near the head joint (eye offset of a few centimetres).
    t, pos, rot, tracked = s.device_stream(0)
    assert np.all(np.linalg.norm(pos - joints[:, 15], axis=1) < 0.2)
    assert 1.0 < s.metadata.user_height < 2.2


def test_damage_golden_is_current(tmp_path):
    """Tests/Golden/session/damage.txt (checked finding by finding by the C# reader) matches this reader."""
    (tmp_path / "session").mkdir()
    G.write_golden(str(tmp_path / "session"))
    for name in (G.DAMAGE_GOLDEN_NAME, G.PYTHON_GOLDEN_NAME):
        with open(os.path.join(SESSION_GOLDEN, name), "rb") as committed, open(tmp_path / "session" / name, "rb") as fresh:
            assert committed.read() == fresh.read(), name


def test_load_cache_memory_maps_frame_arrays(tmp_path):
    cache = _synthetic_cache()
    path = tmp_path / "cache.npz"
    np.savez(path, **{k: v for k, v in cache.items() if k != "meta"}, cond=np.zeros((210, 69), np.float32),
             meta_json=np.array('{"sources": {}}'))
    c = make_sessions.load_cache(str(path))
    assert isinstance(c["joints"], np.memmap) and "cond" not in c and c["meta"] == {"sources": {}}
    np.testing.assert_array_equal(c["joints"], cache["joints"])
