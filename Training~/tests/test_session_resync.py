"""Resynchronisation after a damaged chunk (session.py): linear work however hostile the file, and the same
findings as checking every candidate chunk one by one (the reader's definition, which the C# reader shares)."""
import struct
import zlib

import numpy as np
import pytest

from egomdm_train import golden_session as G
from egomdm_train import session as S


class _OneByOneScanner:
    """The definition: each candidate "CHNK" after the damage checked in turn, its CRC computed in full."""

    def __init__(self, data):
        self.data, self.bytes_scanned = data, 0

    def crc_of(self, pos, length):
        return S.crc32(self.data[pos + 4:pos + S.CHUNK_HEADER_SIZE + length])

    def next_intact(self, start):
        at = start
        while at + S.CHUNK_OVERHEAD <= len(self.data):
            hit = self.data.find(S.CHUNK_SYNC, at)
            if hit < 0:
                return -1
            if S._try_chunk(self.data, hit)[0]:
                return hit
            at = hit + 1
        return -1


def _read_one_by_one(data, monkeypatch):
    with monkeypatch.context() as m:
        m.setattr(S, "_ChunkScanner", _OneByOneScanner)
        return S.read_bytes(data)


def _findings(r):
    return ([(d.kind, d.offset, d.length, d.sequence, d.message, d.chunk_type, d.lost_samples, d.lost_frames,
              repr(d.lost_from), repr(d.lost_to)) for d in r.damage],
            [(c.offset, c.type, c.sequence, c.payload_length, c.used) for c in r.chunks],
            r.session.samples.tobytes(), r.session.frames.tobytes())


def _golden():
    return S.to_bytes(G.golden_session(40, 8), 5, 2)


def _header(type_=b"DEVS", seq=0, length=0):
    return S.CHUNK_SYNC + type_ + struct.pack("<II", seq, length)


def _crafted():
    """Damage written on purpose at the places a scanner can get wrong."""
    data = _golden()
    chunks = S.read_bytes(data).chunks
    c1, c2, c3 = chunks[1], chunks[2], chunks[3]
    end = len(data)
    cases = {}
    # headers back to back, each claiming the rest of the file (the case that was quadratic), then the rest
    hostile = b"".join(_header(length=end - 40 - 20 * k) for k in range(40))
    cases["headers_claiming_the_rest"] = data[:c1.offset] + hostile + data[c1.offset:]
    # a damaged chunk whose claimed length covers the next intact chunks: resumed inside it
    b = bytearray(data)
    b[c1.offset + 12:c1.offset + 16] = struct.pack("<I", c3.offset - c1.offset)
    cases["length_covering_intact_chunks"] = bytes(b)
    # an intact-looking chunk forged inside a damaged payload (CRC right, so it is resumed at)
    body = b"DEVS" + struct.pack("<II", 99, 0)
    forged = S.CHUNK_SYNC + body + struct.pack("<I", zlib.crc32(body))
    b = bytearray(data)
    b[c1.offset + 30:c1.offset + 30 + len(forged)] = forged
    cases["forged_chunk_inside_damage"] = bytes(b)
    # lengths over the limit, beyond the end, a sync cut at the end, syncs overlapping ("CHNKCHNK")
    cases["length_over_limit"] = data[:c2.offset] + _header(length=S.MAX_PAYLOAD_LENGTH + 1) + data[c2.offset:]
    cases["length_beyond_end"] = data[:c2.offset] + _header(length=end) + data[c2.offset:]
    cases["sync_cut_at_the_end"] = data[:-8] + b"CHN"
    cases["syncs_overlapping"] = data[:c2.offset] + b"CHNKCHNKCHN" + data[c2.offset:]
    # every byte of a chunk's CRC wrong, then a header with a zero length and a wrong CRC
    b = bytearray(data)
    for k in range(4):
        b[c2.offset + 20 + c2.payload_length - 4 + k] ^= 0xFF
    cases["crc_bytes_all_wrong"] = bytes(b)
    cases["empty_chunk_bad_crc"] = data[:c3.offset] + _header(length=0) + b"\0\0\0\0" + data[c3.offset:]
    # nothing but headers after the file header; a chunk cut inside its header after damage
    cases["only_headers"] = data[:S.HEADER_SIZE] + b"".join(_header(length=20 * k) for k in range(200))
    cases["cut_in_a_header_after_damage"] = data[:c1.offset + 3] + data[c2.offset:c3.offset + 9]
    return cases


@pytest.mark.parametrize("case", sorted(_crafted()))
def test_crafted_damage_gives_the_findings_of_the_one_by_one_scan(case, monkeypatch):
    data = _crafted()[case]
    got, want = S.read_bytes(data), _read_one_by_one(data, monkeypatch)
    assert got.damage, case
    assert _findings(got) == _findings(want)


def test_seeded_damage_gives_the_findings_of_the_one_by_one_scan(monkeypatch):
    data = _golden()
    rng = np.random.default_rng(5)
    for case in range(150):
        b = bytearray(data)
        for _ in range(int(rng.integers(1, 4))):
            n = int(rng.integers(1, 40))
            at = int(rng.integers(0, len(b) - n))
            if case % 2:  # a chunk sync written into the damage, as a half-overwritten file has
                b[at:at + 4] = S.CHUNK_SYNC
            else:
                b[at:at + n] = rng.integers(0, 256, n, dtype=np.uint8).tobytes()
        got, want = S.read_bytes(bytes(b)), _read_one_by_one(bytes(b), monkeypatch)
        assert _findings(got) == _findings(want), case


def test_crcs_of_overlapping_ranges_match_zlib():
    rng = np.random.default_rng(8)
    data = rng.integers(0, 256, 3_000_000, dtype=np.uint8).tobytes()
    starts = np.concatenate([rng.integers(0, len(data), 300), [0, 5, len(data)]])
    ends = np.array([int(rng.integers(s, len(data) + 1)) for s in starts])
    ends[-3:] = [len(data), 5, len(data)]  # the whole file, an empty range, an empty range at the end
    crcs, scanned = S.crc32_of_ranges(data, starts, ends)
    assert [int(c) for c in crcs] == [zlib.crc32(data[s:e]) for s, e in zip(starts, ends)]
    assert scanned <= len(data)


def hostile_file(n):
    """A file header, then n chunk headers (with 4 zero CRC bytes) that each claim the rest of the file."""
    head = S.file_header()
    total = len(head) + 20 * n
    return head + b"".join(_header(length=total - len(head) - 20 * k - 20) + b"\0\0\0\0" for k in range(n))


def test_crcs_of_many_short_ranges_match_zlib():
    rng = np.random.default_rng(9)
    data = rng.integers(0, 256, 60_000, dtype=np.uint8).tobytes()
    starts = rng.integers(0, len(data), 5000)
    ends = np.minimum(starts + rng.integers(0, 3000, 5000), len(data))
    crcs, scanned = S.crc32_of_ranges(data, starts, ends)
    assert [int(c) for c in crcs] == [zlib.crc32(data[a:b]) for a, b in zip(starts, ends)]
    assert scanned <= len(data)


@pytest.mark.parametrize("size", [64 * 1024, 256 * 1024])
def test_resynchronisation_work_is_linear_in_the_file_size(size):
    """A file full of chunk headers with wrong CRCs, each claiming the rest of the file: the bytes fed to CRC
    stay within twice the file size (checked one by one, they were about size^2 / 40)."""
    head = S.file_header()
    n = (size - len(head)) // 20
    data = hostile_file(n)
    r = S.read_bytes(data)
    assert r.kinds()[0] == "CrcMismatch" and "nothing readable" in r.damage[0].message
    assert r.crc_bytes <= 2 * len(data), r.crc_bytes


@pytest.mark.parametrize("superblock_bits", [3, 4, 6, 12])
def test_prefix_crcs_at_every_point_match_zlib(superblock_bits):
    """Every offset of a file that ends inside a block and a superblock, each superblock size the code allows."""
    rng = np.random.default_rng(superblock_bits)
    data = rng.integers(0, 256, 1000 + 3, dtype=np.uint8).tobytes()
    points = np.arange(len(data) + 1)
    reg, scanned = S._prefix_registers(data, points[::-1].copy(), superblock_bits)  # any order
    assert [int(c) ^ 0xFFFFFFFF for c in reg[::-1]] == [zlib.crc32(data[:p]) for p in points]
    assert scanned <= len(data)


def test_zero_bytes_appended_match_zlib():
    """Z_n against zlib appending n zero bytes, at the edges of the byte digits and beyond 2^24 (the largest chunk)."""
    rng = np.random.default_rng(12)
    n = np.array([0, 1, 7, 255, 256, 257, 65535, 65536, 65537, 2 ** 24 - 1, 2 ** 24, 12 + S.MAX_PAYLOAD_LENGTH,
                  *rng.integers(0, 2 ** 24 + 13, 6)])
    crcs = rng.integers(0, 2 ** 32, len(n), dtype=np.uint64).astype(np.uint32)
    got = S._zeros_appended(crcs, n)
    for c, k, g in zip(crcs.tolist(), n.tolist(), got.tolist()):
        zeros = bytes(k)
        assert g == zlib.crc32(zeros, c) ^ zlib.crc32(zeros, 0), k  # Z_n is linear: the zeros' own CRC cancels
