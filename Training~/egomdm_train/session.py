"""Reader and writer of recorded sessions (``.egosession``), the format of Documentation~/session-format.md.

Mirrors Runtime/Core/Session: for the same content and chunk sizes the writers produce identical bytes, and
the reader reports the same damage findings (kind, byte offset, length, sequence) and recovers the same data.
Arrays are numpy: samples as one structured array (the on-disk record layout), ground truth as float arrays.
"""
from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from typing import List, Optional, Tuple

import numpy as np

FILE_EXTENSION = ".egosession"
MAGIC = b"EGOSESS\x00"
MAJOR_VERSION, MINOR_VERSION = 1, 0
HEADER_SIZE = 16
CHUNK_SYNC = b"CHNK"
CHUNK_HEADER_SIZE, CHUNK_OVERHEAD = 16, 20
MAX_PAYLOAD_LENGTH = 16 * 1024 * 1024
TYPE_META, TYPE_DEVICES, TYPE_BODY, TYPE_END = b"META", b"DEVS", b"BODY", b"END "
NUM_JOINTS = 22
MAX_DEVICES = 8
RECORD_TABLE_HEADER_SIZE = 6
DEFAULT_SAMPLES_PER_CHUNK, DEFAULT_FRAMES_PER_CHUNK = 256, 60

# The on-disk records, packed little-endian: numpy reads and writes them without a per-record loop.
SAMPLE_DTYPE = np.dtype([("device", "u1"), ("flags", "u1"), ("t", "<f8"), ("pos", "<f4", (3,)), ("rot", "<f4", (4,))])
BODY_DTYPE = np.dtype([("t", "<f8"), ("root", "<f4", (3,)), ("joints", "<f4", (NUM_JOINTS, 3)),
                       ("local_rot", "<f4", (NUM_JOINTS, 4))])
assert SAMPLE_DTYPE.itemsize == 38 and BODY_DTYPE.itemsize == 636

# Physical bounds (session-format.md, "Reading and damage"): a record beyond them is dropped as damage. Positions
# per axis in metres (float32 keeps 1 mm there), timestamps in seconds either side of zero (about 115 days).
MAX_ABS_POSITION = 1e4
MAX_ABS_TIMESTAMP = 1e7

DAMAGE_KINDS = ("HeaderCorrupt", "TruncatedChunk", "BadSync", "BadLength", "CrcMismatch", "SequenceGap",
                "MalformedPayload", "InvalidValues", "MissingMetadata", "UnexpectedChunk", "MissingEnd",
                "CountMismatch", "TrailingData")


class SessionFormatError(ValueError):
    """Not a session this reader can read (wrong magic, unknown major version); damage never raises."""


def _crc_table() -> List[int]:
    table = []
    for n in range(256):
        c = n
        for _ in range(8):
            c = 0xEDB88320 ^ (c >> 1) if c & 1 else c >> 1
        table.append(c)
    return table


_TABLE = _crc_table()


def crc32_table_driven(data: bytes) -> int:
    """The IEEE CRC-32 written out (one table lookup per byte): the reference that ``crc32`` must equal."""
    c = 0xFFFFFFFF
    for b in data:
        c = _TABLE[(c ^ b) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF


def crc32(data) -> int:
    """IEEE CRC-32; zlib's C implementation computes the same function as ``crc32_table_driven``, much faster."""
    return zlib.crc32(data) & 0xFFFFFFFF


@dataclass
class DeviceInfo:
    name: str
    nominal_rate: float = 0.0


@dataclass
class SessionMetadata:
    creation_time_unix: float = 0.0
    user_height: float = 0.0
    body_frame_rate: float = 60.0
    devices: List[DeviceInfo] = field(default_factory=lambda: [DeviceInfo("head"), DeviceInfo("left"), DeviceInfo("right")])
    rest_offsets: Optional[np.ndarray] = None  # (22, 3) float32, or None
    model_hash: str = ""
    tags: List[Tuple[str, str]] = field(default_factory=list)

    @staticmethod
    def for_head_and_controllers(rate: float) -> "SessionMetadata":
        return SessionMetadata(devices=[DeviceInfo("head", rate), DeviceInfo("left", rate), DeviceInfo("right", rate)])

    def tag(self, key: str) -> Optional[str]:
        for k, v in self.tags:
            if k == key:
                return v
        return None


@dataclass
class Session:
    metadata: SessionMetadata = field(default_factory=SessionMetadata)
    samples: np.ndarray = field(default_factory=lambda: np.zeros(0, SAMPLE_DTYPE))
    frames: np.ndarray = field(default_factory=lambda: np.zeros(0, BODY_DTYPE))

    @property
    def frame_count(self) -> int:
        return len(self.frames)

    def device_stream(self, device: int):
        """(t [n], pos [n,3], rot [n,4], tracked [n] bool) of one device, in recording order."""
        s = self.samples[self.samples["device"] == device]
        return s["t"].copy(), s["pos"].astype(np.float32), s["rot"].astype(np.float32), (s["flags"] & 1) != 0


def make_samples(device, t, pos, rot, tracked) -> np.ndarray:
    """Packs per-sample columns into the record array (broadcasts scalars)."""
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    out = np.zeros(len(t), SAMPLE_DTYPE)
    out["device"] = device
    out["flags"] = np.asarray(tracked, dtype=bool).astype(np.uint8)
    out["t"] = t
    out["pos"] = pos
    out["rot"] = rot
    return out


def make_frames(t, root, joints, local_rot) -> np.ndarray:
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    out = np.zeros(len(t), BODY_DTYPE)
    out["t"] = t
    out["root"] = root
    out["joints"] = joints
    out["local_rot"] = local_rot
    return out


@dataclass
class Damage:
    """One finding, as the C# SessionDamage: where the damage is and what it cost.

    ``chunk_type``: the affected chunk's type as its header names it (b"" when no header could be read or it
    names no known type). ``lost_samples``/``lost_frames``: records lost with it, -1 when unknown (exact for
    dropped records and CountMismatch; for a chunk lost whole, what its own record table claims).
    ``lost_from``/``lost_to``: time of the last recovered record before the loss and of the first after it (body
    frames for a BODY chunk, device samples otherwise), NaN at an end of the recording or for an untimed finding.
    """
    kind: str
    offset: int
    length: int
    sequence: int
    message: str
    chunk_type: bytes = b""
    lost_samples: int = -1
    lost_frames: int = -1
    lost_from: float = float("nan")
    lost_to: float = float("nan")

    def __str__(self) -> str:
        return f"{self.kind} at byte {self.offset} (+{self.length}), chunk #{self.sequence}: {self.message}"


@dataclass
class ChunkInfo:
    offset: int
    type: bytes
    sequence: int
    payload_length: int
    used: bool


@dataclass
class ReadResult:
    session: Session
    damage: List[Damage]
    chunks: List[ChunkInfo]
    minor_version: int
    skipped_unknown_chunks: int
    crc_bytes: int = 0  # bytes the reader fed to CRC-32: the work of reading, linear in the file's size

    @property
    def is_clean(self) -> bool:
        return not self.damage

    def kinds(self) -> List[str]:
        return [d.kind for d in self.damage]


# ---------------------------------------------------------------------------------------------------- writing

def _string(s: str) -> bytes:
    b = (s or "").encode("utf-8")
    if len(b) > 0xFFFF:
        raise ValueError("a metadata string is longer than 65535 UTF-8 bytes")
    return struct.pack("<H", len(b)) + b


def encode_metadata(m: SessionMetadata) -> bytes:
    if not 1 <= len(m.devices) <= MAX_DEVICES:
        raise ValueError(f"a session has 1..{MAX_DEVICES} devices, not {len(m.devices)}")
    out = [struct.pack("<dffB", m.creation_time_unix, m.user_height, m.body_frame_rate, len(m.devices))]
    for d in m.devices:
        out.append(_string(d.name) + struct.pack("<f", d.nominal_rate))
    if m.rest_offsets is None:
        out.append(b"\x00")
    else:
        offsets = np.asarray(m.rest_offsets, dtype="<f4")
        if offsets.shape != (NUM_JOINTS, 3):
            raise ValueError("rest_offsets must be (22, 3)")
        out.append(b"\x01" + offsets.tobytes())
    out.append(_string(m.model_hash))
    if len(m.tags) > 0xFFFF:
        raise ValueError("too many tags")
    out.append(struct.pack("<H", len(m.tags)))
    for k, v in m.tags:
        out.append(_string(k) + _string(v))
    return b"".join(out)


def file_header() -> bytes:
    h = MAGIC + struct.pack("<HH", MAJOR_VERSION, MINOR_VERSION)
    return h + struct.pack("<I", crc32(h))


def chunk(type_: bytes, sequence: int, payload: bytes) -> bytes:
    body = type_ + struct.pack("<II", sequence, len(payload)) + payload
    return CHUNK_SYNC + body + struct.pack("<I", crc32(body))


def _records_payload(records: np.ndarray) -> bytes:
    return struct.pack("<IH", len(records), records.dtype.itemsize) + records.tobytes()


class SessionWriter:
    """Streams a recording like the C# SessionWriter: a DEVS chunk every N samples, a BODY chunk every M frames."""

    def __init__(self, f, metadata: SessionMetadata, samples_per_chunk: int = DEFAULT_SAMPLES_PER_CHUNK,
                 frames_per_chunk: int = DEFAULT_FRAMES_PER_CHUNK):
        if samples_per_chunk < 1 or frames_per_chunk < 1:
            raise ValueError("chunk sizes must be positive")
        self._f = f
        self._n, self._m = samples_per_chunk, frames_per_chunk
        self._device_count = len(metadata.devices)
        self._samples: List[np.ndarray] = []
        self._frames: List[np.ndarray] = []
        self._pending_samples = self._pending_frames = 0
        self._sequence = 0
        self.total_samples = self.total_frames = 0
        self._finished = False
        meta = encode_metadata(metadata)
        f.write(file_header())
        self._write(TYPE_META, meta)

    def _write(self, type_: bytes, payload: bytes) -> None:
        self._f.write(chunk(type_, self._sequence, payload))
        self._sequence += 1

    def append_samples(self, records: np.ndarray) -> None:
        """Appends sample records (SAMPLE_DTYPE) in order; records of unknown devices are refused (ValueError)."""
        if self._finished:
            raise ValueError("writer is finished")
        records = np.asarray(records, dtype=SAMPLE_DTYPE).reshape(-1)
        if np.any(records["device"] >= self._device_count):
            raise ValueError("sample names a device the metadata does not list")
        i = 0
        while i < len(records):
            take = min(self._n - self._pending_samples, len(records) - i)
            self._samples.append(records[i:i + take])
            self._pending_samples += take
            self.total_samples += take
            i += take
            if self._pending_samples == self._n:
                self._emit_samples()

    def append_frames(self, records: np.ndarray) -> None:
        if self._finished:
            raise ValueError("writer is finished")
        records = np.asarray(records, dtype=BODY_DTYPE).reshape(-1)
        i = 0
        while i < len(records):
            take = min(self._m - self._pending_frames, len(records) - i)
            self._frames.append(records[i:i + take])
            self._pending_frames += take
            self.total_frames += take
            i += take
            if self._pending_frames == self._m:
                self._emit_frames()

    def _emit_samples(self) -> None:
        if self._pending_samples:
            self._write(TYPE_DEVICES, _records_payload(np.concatenate(self._samples)))
            self._samples, self._pending_samples = [], 0

    def _emit_frames(self) -> None:
        if self._pending_frames:
            self._write(TYPE_BODY, _records_payload(np.concatenate(self._frames)))
            self._frames, self._pending_frames = [], 0

    def flush(self) -> None:
        if self._finished:
            return
        self._emit_samples()
        self._emit_frames()
        self._f.flush()

    def finish(self) -> None:
        if self._finished:
            return
        self._emit_samples()
        self._emit_frames()
        self._write(TYPE_END, struct.pack("<II", self.total_samples & 0xFFFFFFFF, self.total_frames & 0xFFFFFFFF))
        self._f.flush()
        self._finished = True


class _Buffer:
    def __init__(self):
        self.parts: List[bytes] = []

    def write(self, b: bytes) -> None:
        self.parts.append(bytes(b))

    def flush(self) -> None:
        pass


def to_bytes(session: Session, samples_per_chunk: int = DEFAULT_SAMPLES_PER_CHUNK,
             frames_per_chunk: int = DEFAULT_FRAMES_PER_CHUNK) -> bytes:
    """The canonical layout (META, all DEVS, all BODY, END): byte-identical to the C# SessionWriter.Write."""
    buf = _Buffer()
    w = SessionWriter(buf, session.metadata, samples_per_chunk, frames_per_chunk)
    w.append_samples(session.samples)
    w._emit_samples()
    w.append_frames(session.frames)
    w.finish()
    return b"".join(buf.parts)


def write_session(path: str, session: Session, samples_per_chunk: int = DEFAULT_SAMPLES_PER_CHUNK,
                  frames_per_chunk: int = DEFAULT_FRAMES_PER_CHUNK, inputs=()) -> None:
    """Writes the whole file beside ``path`` and renames it over ``path``, fsync-ed (a recording): a writer
    stopped midway leaves the previous file whole. An output that is one of ``inputs`` is refused."""
    from .atomic import write_bytes_atomic
    write_bytes_atomic(path, to_bytes(session, samples_per_chunk, frames_per_chunk), fsync=True, inputs=inputs)


# ---------------------------------------------------------------------------------------------------- reading

class _Cursor:
    """Bounds-checked reads over a META payload: running past the end sets ``ok`` instead of raising."""

    def __init__(self, data: bytes):
        self.d, self.at, self.ok = data, 0, True

    def take(self, n: int) -> Optional[bytes]:
        if not self.ok or len(self.d) - self.at < n:
            self.ok = False
            return None
        b = self.d[self.at:self.at + n]
        self.at += n
        return b

    def unpack(self, fmt: str, default):
        b = self.take(struct.calcsize(fmt))
        return struct.unpack(fmt, b)[0] if b is not None else default

    def string(self) -> str:
        n = self.unpack("<H", 0)
        b = self.take(n)
        return b.decode("utf-8", errors="replace") if b is not None else ""


def decode_metadata(payload: bytes) -> Tuple[Optional[SessionMetadata], Optional[str]]:
    c = _Cursor(payload)
    m = SessionMetadata(devices=[])
    m.creation_time_unix = c.unpack("<d", 0.0)
    m.user_height = c.unpack("<f", 0.0)
    m.body_frame_rate = c.unpack("<f", 0.0)
    n = c.unpack("<B", 0)
    if c.ok and not 1 <= n <= MAX_DEVICES:
        return None, f"device count {n} outside 1..{MAX_DEVICES}"
    for _ in range(n):
        if not c.ok:
            break
        name = c.string()
        m.devices.append(DeviceInfo(name, c.unpack("<f", 0.0)))
    has_shape = c.unpack("<B", 0)
    if c.ok and has_shape > 1:
        return None, f"body-shape flag {has_shape} is neither 0 nor 1"
    if has_shape == 1:
        b = c.take(NUM_JOINTS * 12)
        if b is not None:
            m.rest_offsets = np.frombuffer(b, dtype="<f4").reshape(NUM_JOINTS, 3).astype(np.float32)
    m.model_hash = c.string()
    tag_count = c.unpack("<H", 0)
    for _ in range(tag_count):
        if not c.ok:
            break
        k = c.string()
        m.tags.append((k, c.string()))
    if not c.ok:
        return None, f"fields run past the {len(payload)}-byte payload"
    finite = np.isfinite([m.creation_time_unix, m.user_height, m.body_frame_rate]).all()
    if m.rest_offsets is not None:
        finite = finite and np.isfinite(m.rest_offsets).all()
    if not finite:
        return None, "non-finite numbers"
    return m, None


def _type_name(t: bytes) -> str:
    return "".join(chr(b) if 0x20 <= b < 0x7F else "?" for b in t)


def _try_chunk(data: bytes, pos: int, crc_of=None):
    """(ok, type, sequence, length, failure kind, why) for the chunk at ``pos``, checks in the C# order.
    ``crc_of(pos, length)`` gives the CRC of the chunk's type, header and payload (default: computed here)."""
    available = len(data) - pos
    if data[pos:pos + min(4, available)] != CHUNK_SYNC[:min(4, available)]:
        return False, b"", 0, 0, "BadSync", 'no chunk sync marker "CHNK" where a chunk should start'
    if available < CHUNK_HEADER_SIZE:
        return False, b"", 0, 0, "TruncatedChunk", f"file ends inside a chunk header ({available} of {CHUNK_HEADER_SIZE} bytes)"
    type_ = data[pos + 4:pos + 8]
    sequence, length = struct.unpack_from("<II", data, pos + 8)
    if length > MAX_PAYLOAD_LENGTH:
        return False, type_, sequence, 0, "BadLength", f"payload length {length} over the limit of {MAX_PAYLOAD_LENGTH}"
    if available < CHUNK_OVERHEAD + length:
        return (False, type_, sequence, length, "TruncatedChunk",
                f"file ends inside chunk {_type_name(type_)} #{sequence} ({available} of {CHUNK_OVERHEAD + length} bytes present)")
    stored = struct.unpack_from("<I", data, pos + CHUNK_HEADER_SIZE + length)[0]
    actual = crc_of(pos, length) if crc_of is not None else crc32(data[pos + 4:pos + CHUNK_HEADER_SIZE + length])
    if stored != actual:
        return (False, type_, sequence, length, "CrcMismatch",
                f"CRC mismatch in chunk {_type_name(type_)} #{sequence} (stored 0x{stored:08X}, computed 0x{actual:08X})")
    return True, type_, sequence, length, None, None


# ---- resynchronisation in linear time
#
# After a damaged chunk the reader resumes at the first later "CHNK" that starts an intact chunk. Checking each
# candidate by computing its CRC costs its claimed length, so a file full of headers that each claim the rest
# of the file would take time in the square of its size. Instead every candidate's CRC comes from prefix CRCs:
# with F(k) the CRC-32 of the file's first k bytes, the CRC of bytes [a, b) is F(b) xor Z_(b-a)(F(a)), where
# Z_n (appending n zero bytes to the CRC register, as zlib's crc32_combine) is linear over GF(2). The findings
# are the same as checking each candidate.
#
# All of it is array work, no Python step per candidate (a file of fake headers has one every 20 bytes):
# - F at every 8-byte boundary: zlib gives the CRC register at the start of every superblock of a few KiB;
#   the register after each 8-byte block from zero (linear, so a xor of one lookup per 16-bit word) is
#   then chained through the blocks of all superblocks at once, one block position at a time.
# - F at any point: from the boundary below it, the 0..7 bytes left in 4-, 2- and 1-byte steps (slicing tables).
# - Z_n for every candidate at once: one lookup per byte of the CRC per byte of n, from tables of Z_(m 256^d).

_U32 = np.uint32
_ZERO_POWERS = 25  # 2^25 bytes > the largest chunk a CRC covers (12 + MAX_PAYLOAD_LENGTH)
_zero_tables: List[np.ndarray] = []
_crc_tables: dict = {}


def _zero_operator_tables() -> List[np.ndarray]:
    """[k] -> (4, 256) uint32: Z_(2^k) applied to byte q of a CRC value is table[k][q][byte]."""
    if _zero_tables:
        return _zero_tables
    bits = np.arange(32, dtype=np.uint64)
    one_zero = zlib.crc32(b"\0", 0)
    columns = np.array([zlib.crc32(b"\0", 1 << int(i)) ^ one_zero for i in bits], dtype=np.uint32)  # Z_1 e_i
    for _ in range(_ZERO_POWERS):
        table = _byte_tables(columns[None])[0]
        _zero_tables.append(table)
        columns = _apply_zero_table(table, columns)  # Z_(2^(k+1)) e_i = Z_(2^k) Z_(2^k) e_i
    return _zero_tables


def _byte_tables(columns: np.ndarray) -> np.ndarray:
    """(m, 32) images of the unit vectors under m linear maps -> (m, 4, 256): each map's image of byte q = b."""
    byte = np.arange(256, dtype=np.uint32)
    out = np.zeros((len(columns), 4, 256), dtype=np.uint32)
    for bit in range(8):
        on = ((byte >> bit) & 1).astype(bool)
        out[:, :, on] ^= columns.reshape(-1, 4, 8)[:, :, bit, None]
    return out


def _apply_zero_table(table: np.ndarray, v: np.ndarray) -> np.ndarray:
    return (table[0][v & 0xFF] ^ table[1][(v >> 8) & 0xFF] ^ table[2][(v >> 16) & 0xFF] ^ table[3][v >> 24])


def _tables() -> dict:
    """The lookup tables of the array CRC, built once."""
    if _crc_tables:
        return _crc_tables
    t = np.array(_TABLE, dtype=np.uint32)
    slices = [t]  # slices[m][b]: the register after byte b and m zero bytes, from zero
    for _ in range(7):
        slices.append((slices[-1] >> _U32(8)) ^ t[slices[-1] & _U32(0xFF)])
    word = np.arange(65536, dtype=np.uint32)
    lo, hi = word & 0xFF, word >> 8
    _crc_tables["slices"] = np.stack(slices)
    # words[k][u]: the register after an 8-byte block whose 16-bit word k is u and whose other bytes are zero
    _crc_tables["words"] = np.stack([slices[7 - 2 * k][lo] ^ slices[6 - 2 * k][hi] for k in range(4)])
    zero = _zero_operator_tables()
    digits = []
    for d in range(3):  # Z_(m 256^d), m = 0..255, as byte tables flattened to [(m * 4 + q) * 256 + b]
        cols = np.empty((256, 32), dtype=np.uint32)
        cols[0] = _U32(1) << np.arange(32, dtype=np.uint32)
        for m in range(1, 256):
            cols[m] = _apply_zero_table(zero[8 * d], cols[m - 1])
        digits.append(_byte_tables(cols).reshape(-1))
    _crc_tables["digits"] = digits
    return _crc_tables


def _zeros_appended(crcs: np.ndarray, n: np.ndarray) -> np.ndarray:
    """Z_n applied to each CRC: the CRC of the same bytes followed by n zero bytes, less that of the zeros."""
    out = np.asarray(crcs, dtype=np.uint32)
    n = np.asarray(n, dtype=np.int64)
    for d, table in enumerate(_tables()["digits"]):
        base = ((n >> (8 * d)) & 0xFF).astype(np.uint32) << _U32(10)
        if not base.any():
            continue
        out = (table[base + (out & 0xFF)] ^ table[(base + _U32(256)) + ((out >> 8) & 0xFF)]
               ^ table[(base + _U32(512)) + ((out >> 16) & 0xFF)] ^ table[(base + _U32(768)) + (out >> 24)])
    zero = _zero_operator_tables()
    for k in range(24, _ZERO_POWERS):  # beyond the digit tables (chunks over 16 MiB): bit by bit
        sel = ((n >> k) & 1) != 0
        if sel.any():
            out = out.copy()
            out[sel] = _apply_zero_table(zero[k], out[sel])
    return out


def _prefix_registers(data: bytes, points: np.ndarray, superblock_bits: int = 12) -> Tuple[np.ndarray, int]:
    """The CRC register (complemented CRC) after ``data[:p]`` for every p in ``points`` (0 <= p <= len(data)),
    and the bytes fed to zlib."""
    tables = _tables()
    slices, words = tables["slices"], tables["words"]
    size = 1 << superblock_bits
    supers = (int(points.max()) >> superblock_bits) + 1 if len(points) else 0
    raw = np.zeros(supers * size + 8, dtype=np.uint8)
    used = min(len(data), supers * size)
    raw[:used] = np.frombuffer(data, dtype=np.uint8, count=used)
    view, c = memoryview(data), 0
    starts = np.empty(supers, dtype=np.uint32)
    for s in range(supers):  # the register at each superblock's start, from zlib
        starts[s] = c
        c = zlib.crc32(view[s * size:(s + 1) * size], c)
    starts ^= _U32(0xFFFFFFFF)
    blocks = size >> 3
    w = raw[:supers * size].view("<u2").reshape(supers, blocks, 4)
    from_zero = np.ascontiguousarray((words[0][w[:, :, 0]] ^ words[1][w[:, :, 1]] ^ words[2][w[:, :, 2]]
                                      ^ words[3][w[:, :, 3]]).T)  # [block, superblock]
    t0, t1, t2, t3 = _zero_operator_tables()[3]  # Z_8
    reg = np.empty((blocks, supers), dtype=np.uint32)
    reg[0] = starts
    for j in range(blocks - 1):
        x = reg[j]
        reg[j + 1] = t0[x & 0xFF] ^ t1[(x >> 8) & 0xFF] ^ t2[(x >> 16) & 0xFF] ^ t3[x >> 24] ^ from_zero[j]
    q = points >> 3
    out = reg[q & (blocks - 1), q >> (superblock_bits - 3)]
    rest = raw.view("<u8")[q]  # the block holding the 0..7 bytes left
    left = points & 7
    x = out ^ (rest & 0xFFFFFFFF).astype(np.uint32)
    step = slices[3][x & 0xFF] ^ slices[2][(x >> 8) & 0xFF] ^ slices[1][(x >> 16) & 0xFF] ^ slices[0][x >> 24]
    four = (left & 4) != 0
    out = np.where(four, step, out)
    rest = np.where(four, rest >> np.uint64(32), rest)
    x = out ^ (rest & 0xFFFF).astype(np.uint32)
    step = slices[1][x & 0xFF] ^ slices[0][(x >> 8) & 0xFF] ^ (out >> _U32(16))
    two = (left & 2) != 0
    out = np.where(two, step, out)
    rest = np.where(two, rest >> np.uint64(16), rest)
    x = out ^ (rest & 0xFF).astype(np.uint32)
    out = np.where((left & 1) != 0, slices[0][x & 0xFF] ^ (out >> _U32(8)), out)
    return out, used


def crc32_of_ranges(data: bytes, starts: np.ndarray, ends: np.ndarray) -> Tuple[np.ndarray, int]:
    """CRC-32 of ``data[starts[i]:ends[i]]`` for every i, in time linear in len(data) + len(starts) however the
    ranges overlap; also returns the bytes fed to zlib (at most len(data), each once)."""
    starts, ends = np.asarray(starts, dtype=np.int64), np.asarray(ends, dtype=np.int64)
    if len(starts) == 0:
        return np.zeros(0, dtype=np.uint32), 0
    reg, scanned = _prefix_registers(data, np.concatenate([starts, ends]))
    reg ^= _U32(0xFFFFFFFF)  # F: the CRC of each prefix
    fa, fb = reg[:len(starts)], reg[len(starts):]
    return fb ^ _zeros_appended(fa, ends - starts), scanned


class _ChunkScanner:
    """Every "CHNK" in the file with its chunk's CRC (where its claimed length fits in the file), computed once in
    linear time: which candidates start an intact chunk, and the CRC any later check of one of them needs."""

    def __init__(self, data: bytes):
        self.data = data
        raw = np.frombuffer(data, dtype=np.uint8)
        if len(raw) >= 4:
            s0, s1, s2, s3 = CHUNK_SYNC
            hits = np.flatnonzero((raw[:-3] == s0) & (raw[1:-2] == s1) & (raw[2:-1] == s2) & (raw[3:] == s3))
        else:
            hits = np.zeros(0, dtype=np.int64)
        self.hits = hits.astype(np.int64)
        self.crc = np.zeros(len(hits), dtype=np.uint32)
        self.valid = np.zeros(len(hits), dtype=bool)
        whole_header = self.hits + CHUNK_HEADER_SIZE <= len(data)
        idx = np.flatnonzero(whole_header)
        h = self.hits[idx]
        length = np.zeros(len(h), dtype=np.int64)
        for b in range(4):
            length |= raw[h + 12 + b].astype(np.int64) << (8 * b)
        fits = (length <= MAX_PAYLOAD_LENGTH) & (h + CHUNK_OVERHEAD + length <= len(data))
        idx, h, length = idx[fits], h[fits], length[fits]
        end = h + CHUNK_HEADER_SIZE + length
        crc, self.bytes_scanned = crc32_of_ranges(data, h + 4, end)
        stored = np.zeros(len(h), dtype=np.uint32)
        for b in range(4):
            stored |= raw[end + b].astype(np.uint32) << np.uint32(8 * b)
        self.crc[idx] = crc
        self.valid[idx] = crc == stored
        self.intact = self.hits[self.valid]

    def crc_of(self, pos: int, length: int) -> int:
        return int(self.crc[np.searchsorted(self.hits, pos)])

    def next_intact(self, start: int) -> int:
        """The first intact chunk at or after ``start``, or -1."""
        i = int(np.searchsorted(self.intact, start))
        return int(self.intact[i]) if i < len(self.intact) else -1


class _State:
    def __init__(self):
        self.damage: List[Damage] = []
        self.chunks: List[ChunkInfo] = []
        self.samples: List[np.ndarray] = []
        self.frames: List[np.ndarray] = []
        self.sample_count = self.frame_count = 0  # recovered so far
        self.metadata: Optional[SessionMetadata] = None
        self.max_device = -1
        self.recorded_samples = self.recorded_frames = 0
        self.saw_end = False
        self.end_counts = (0, 0)
        self.end_offset = self.end_sequence = 0
        self.skipped_unknown = 0
        self.crc_bytes = 0
        # Per finding: the recovered samples and frames before and after it (None: untimed), to date the loss
        # once everything is read.
        self._anchors: List[Optional[Tuple[int, int, int, int]]] = []

    def add(self, kind, offset, length, sequence, message, chunk_type=b"", lost_samples=-1, lost_frames=-1):
        """A loss between what was recovered so far and what follows."""
        self.add_around(kind, offset, length, sequence, message, chunk_type, lost_samples, lost_frames,
                        self.sample_count, self.frame_count)

    def add_around(self, kind, offset, length, sequence, message, chunk_type, lost_samples, lost_frames,
                   samples_before, frames_before):
        """A loss inside a chunk whose good records, recovered from the given counts on, were kept."""
        self.damage.append(Damage(kind, int(offset), int(length), int(sequence), message, chunk_type,
                                  int(lost_samples), int(lost_frames)))
        self._anchors.append((samples_before, frames_before, self.sample_count, self.frame_count))

    def add_untimed(self, kind, offset, length, sequence, message, chunk_type=b"", lost_samples=0, lost_frames=0):
        """A finding that loses no timed data (a header, metadata, totals)."""
        self.damage.append(Damage(kind, int(offset), int(length), int(sequence), message, chunk_type,
                                  int(lost_samples), int(lost_frames)))
        self._anchors.append(None)

    def date_losses(self, sample_t: np.ndarray, frame_t: np.ndarray) -> None:
        """The time range of each loss: from the last recovered timestamp before it to the first after it, in
        the body frames for a BODY chunk, in the device samples otherwise; NaN at an end of the recording."""
        for d, a in zip(self.damage, self._anchors):
            if a is None:
                continue
            body = d.chunk_type == TYPE_BODY or (len(sample_t) == 0 and len(frame_t) > 0)
            t, before, after = (frame_t, a[1], a[3]) if body else (sample_t, a[0], a[2])
            if before > 0:
                d.lost_from = float(t[before - 1])
            if after < len(t):
                d.lost_to = float(t[after])


def _claimed_content(data: bytes, pos: int, failure: str, type_: bytes, length: int):
    """(type, samples, frames) a failed chunk's header says it held: its type when it names a known one, and its
    record count when the record table at the start of its payload agrees with its length (the writer's claim:
    nothing of it was read)."""
    if failure == "BadSync" or len(data) - pos < CHUNK_HEADER_SIZE:
        return b"", -1, -1
    if type_ in (TYPE_META, TYPE_END):
        return type_, 0, 0
    if type_ not in (TYPE_DEVICES, TYPE_BODY):
        return b"", -1, -1
    if failure == "BadLength":
        return type_, -1, -1
    at = pos + CHUNK_HEADER_SIZE
    if len(data) - at < RECORD_TABLE_HEADER_SIZE:
        return type_, -1, -1
    n, size = struct.unpack_from("<IH", data, at)
    min_size = SAMPLE_DTYPE.itemsize if type_ == TYPE_DEVICES else BODY_DTYPE.itemsize
    if size < min_size or RECORD_TABLE_HEADER_SIZE + n * size != length:
        return type_, -1, -1
    return (type_, n, 0) if type_ == TYPE_DEVICES else (type_, 0, n)


def _positions_in_bounds(p: np.ndarray) -> np.ndarray:
    """Per record, all coordinates within +-MAX_ABS_POSITION (compared in float32, as the C# reader)."""
    axes = tuple(range(1, p.ndim))
    return (np.abs(p) <= np.float32(MAX_ABS_POSITION)).all(axis=axes)


def _time_in_bounds(t: np.ndarray) -> np.ndarray:
    return (t >= -MAX_ABS_TIMESTAMP) & (t <= MAX_ABS_TIMESTAMP)


def _record_table(payload: bytes, min_size: int):
    if len(payload) < RECORD_TABLE_HEADER_SIZE:
        return None, None, f"payload of {len(payload)} bytes has no record table"
    n, size = struct.unpack_from("<IH", payload, 0)
    if size < min_size:
        return None, None, f"record size {size} below {min_size}"
    if RECORD_TABLE_HEADER_SIZE + n * size != len(payload):
        return None, None, f"{n} records of {size} bytes do not fill the {len(payload)}-byte payload"
    return n, size, None


def _records(payload: bytes, n: int, size: int, dtype: np.dtype) -> np.ndarray:
    """The first ``dtype.itemsize`` bytes of each record: newer, longer records keep their known prefix."""
    raw = np.frombuffer(payload, dtype=np.uint8, offset=RECORD_TABLE_HEADER_SIZE).reshape(n, size)
    return np.ascontiguousarray(raw[:, :dtype.itemsize]).view(dtype).reshape(n).copy()


def _read_samples(payload, sequence, pos, st: _State) -> bool:
    chunk_bytes = CHUNK_OVERHEAD + len(payload)
    n, size, why = _record_table(payload, SAMPLE_DTYPE.itemsize)
    if why:
        st.add("MalformedPayload", pos, chunk_bytes, sequence, "DEVS: " + why, TYPE_DEVICES)
        return False
    rec = _records(payload, n, size, SAMPLE_DTYPE)
    limit = len(st.metadata.devices) if st.metadata is not None else MAX_DEVICES
    bad_device = np.nonzero(rec["device"] >= limit)[0]
    if len(bad_device):
        i = int(bad_device[0])
        st.add("MalformedPayload", pos, chunk_bytes, sequence,
               f"DEVS: record {i} names device {int(rec['device'][i])}, the session has {limit}", TYPE_DEVICES, n, 0)
        return False
    rec["flags"] &= 1
    good_t = np.isfinite(rec["t"])
    finite_pos = np.isfinite(rec["pos"]).all(axis=1)
    bad_rot = ~np.isfinite(rec["rot"]).all(axis=1)
    # Finite but impossible (a stray exponent): no headset is 10 km away or 4 months into a session.
    out_of_bounds = good_t & (~_time_in_bounds(rec["t"]) | (finite_pos & ~_positions_in_bounds(rec["pos"])))
    keep = good_t & ~out_of_bounds
    rec["pos"][~finite_pos] = 0.0
    rec["flags"][~finite_pos] = 0
    rec["rot"][bad_rot] = (0.0, 0.0, 0.0, 1.0)
    dropped, oob = int((~good_t).sum()), int(out_of_bounds.sum())
    repaired = int(((~finite_pos | bad_rot) & keep).sum())
    rec = rec[keep]
    if len(rec):
        st.max_device = max(st.max_device, int(rec["device"].max()))
    first = st.sample_count
    st.samples.append(rec)
    st.sample_count += len(rec)
    st.recorded_samples += n
    if dropped + repaired + oob:
        st.add_around("InvalidValues", pos, chunk_bytes, sequence,
                      f"DEVS: {dropped} samples with a non-finite timestamp dropped, {repaired} with non-finite position or rotation repaired"
                      + (f", {oob} with a timestamp or position out of bounds dropped" if oob else ""),
                      TYPE_DEVICES, dropped + oob, 0, first, st.frame_count)
    return True


def _read_frames(payload, sequence, pos, st: _State) -> bool:
    chunk_bytes = CHUNK_OVERHEAD + len(payload)
    n, size, why = _record_table(payload, BODY_DTYPE.itemsize)
    if why:
        st.add("MalformedPayload", pos, chunk_bytes, sequence, "BODY: " + why, TYPE_BODY)
        return False
    rec = _records(payload, n, size, BODY_DTYPE)
    ok = (np.isfinite(rec["t"]) & np.isfinite(rec["root"]).all(axis=1)
          & np.isfinite(rec["joints"]).all(axis=(1, 2)) & np.isfinite(rec["local_rot"]).all(axis=(1, 2)))
    in_bounds = _time_in_bounds(rec["t"]) & _positions_in_bounds(rec["root"]) & _positions_in_bounds(rec["joints"])
    keep = ok & in_bounds
    first = st.frame_count
    st.frames.append(rec[keep])
    st.frame_count += int(keep.sum())
    st.recorded_frames += n
    dropped, oob = int((~ok).sum()), int((ok & ~in_bounds).sum())
    if dropped + oob:
        st.add_around("InvalidValues", pos, chunk_bytes, sequence,
                      f"BODY: {dropped} frames with non-finite values dropped"
                      + (f", {oob} with a timestamp or position out of bounds dropped" if oob else ""),
                      TYPE_BODY, 0, dropped + oob, st.sample_count, first)
    return True


def _dispatch(payload: bytes, type_: bytes, sequence: int, pos: int, st: _State) -> bool:
    if type_ == TYPE_META:
        if st.metadata is not None:
            st.add_untimed("UnexpectedChunk", pos, CHUNK_OVERHEAD + len(payload), sequence,
                           "a second META chunk; the first one is kept", type_)
            return False
        meta, why = decode_metadata(payload)
        if meta is None:
            st.add_untimed("MalformedPayload", pos, CHUNK_OVERHEAD + len(payload), sequence, "META: " + why, type_)
            return False
        st.metadata = meta
        return True
    if type_ == TYPE_DEVICES:
        return _read_samples(payload, sequence, pos, st)
    if type_ == TYPE_BODY:
        return _read_frames(payload, sequence, pos, st)
    if type_ == TYPE_END:
        st.saw_end = True
        if len(payload) < 8:
            st.add_untimed("MalformedPayload", pos, CHUNK_OVERHEAD + len(payload), sequence,
                           f"END payload has {len(payload)} bytes, needs 8", type_)
            return False
        st.end_counts = struct.unpack_from("<II", payload, 0)
        st.end_offset, st.end_sequence = pos, sequence
        return True
    st.skipped_unknown += 1
    return False


def read_bytes(data: bytes) -> ReadResult:
    """Reads a session; damage becomes findings, only a non-session raises SessionFormatError."""
    data = bytes(data)
    if len(data) < len(MAGIC) or data[:len(MAGIC)] != MAGIC:
        raise SessionFormatError('not an .egosession file: it does not start with the bytes "EGOSESS\\0" '
                                 "(Documentation~/session-format.md)")
    st = _State()
    minor = 0
    if len(data) < HEADER_SIZE:
        st.add_untimed("HeaderCorrupt", 0, len(data), -1,
               f"file header cut off after {len(data)} of {HEADER_SIZE} bytes; version 1.0 assumed")
    else:
        major, minor_read = struct.unpack_from("<HH", data, 8)
        if crc32(data[:12]) != struct.unpack_from("<I", data, 12)[0]:
            st.add_untimed("HeaderCorrupt", 0, HEADER_SIZE, -1,
                   f"file header CRC wrong (version field reads {major}.{minor_read}); version 1.0 assumed")
        elif major != MAJOR_VERSION:
            raise SessionFormatError(f"session format version {major}.{minor_read} is not supported: "
                                     f"this reader knows version {MAJOR_VERSION}.x")
        else:
            minor = minor_read

    pos, expected, after_loss = HEADER_SIZE, 0, False
    scanner: Optional[_ChunkScanner] = None
    while pos < len(data):
        if st.saw_end:
            st.add_untimed("TrailingData", pos, len(data) - pos, -1, f"{len(data) - pos} bytes after the END chunk ignored")
            break
        ok, type_, sequence, length, failure, why = _try_chunk(data, pos, scanner.crc_of if scanner else None)
        if scanner is None and (ok or failure == "CrcMismatch"):
            st.crc_bytes += CHUNK_HEADER_SIZE - 4 + length
        if ok:
            if not (sequence == expected or (after_loss and sequence == expected + 1)):
                tail = f": chunks {expected}..{sequence - 1} lost" if sequence > expected else ": out of order"
                st.add("SequenceGap", pos, 0, sequence, f"chunk sequence {sequence}, expected {expected}" + tail)
            expected, after_loss = sequence + 1, False
            used = _dispatch(data[pos + CHUNK_HEADER_SIZE:pos + CHUNK_HEADER_SIZE + length], type_, sequence, pos, st)
            st.chunks.append(ChunkInfo(pos, type_, sequence, length, used))
            pos += CHUNK_OVERHEAD + length
            continue
        if scanner is None:  # the first damage: index every candidate once
            scanner = _ChunkScanner(data)
            st.crc_bytes += scanner.bytes_scanned
        nxt = scanner.next_intact(pos + 1)
        lost = (len(data) if nxt < 0 else nxt) - pos
        tail = f"; nothing readable in the last {lost} bytes" if nxt < 0 else f"; skipped {lost} bytes, resumed at byte {nxt}"
        st.add(failure, pos, lost, expected, why + tail, *_claimed_content(data, pos, failure, type_, length))
        if nxt < 0:
            break
        after_loss, pos = True, nxt

    if st.metadata is None:
        st.metadata = SessionMetadata()
        for d in range(3, st.max_device + 1):
            st.metadata.devices.append(DeviceInfo(f"device{d}"))
        st.add_untimed("MissingMetadata", HEADER_SIZE, 0, 0,
               "no intact META chunk; defaults used (head, left, right; unknown rates, height and body shape)")
    if not st.saw_end:
        st.add("MissingEnd", len(data), 0, -1, "no END chunk: the recording was not closed")
    elif st.end_counts != (st.recorded_samples, st.recorded_frames):
        st.add_untimed("CountMismatch", st.end_offset, 0, st.end_sequence,
                       f"END counts {st.end_counts[0]} samples and {st.end_counts[1]} frames, "
                       f"{st.recorded_samples} and {st.recorded_frames} were found", TYPE_END,
                       max(0, st.end_counts[0] - st.recorded_samples), max(0, st.end_counts[1] - st.recorded_frames))
    samples = np.concatenate(st.samples) if st.samples else np.zeros(0, SAMPLE_DTYPE)
    frames = np.concatenate(st.frames) if st.frames else np.zeros(0, BODY_DTYPE)
    st.date_losses(samples["t"], frames["t"])
    return ReadResult(Session(st.metadata, samples, frames), st.damage, st.chunks, minor, st.skipped_unknown, st.crc_bytes)


def read_session(path: str) -> ReadResult:
    with open(path, "rb") as f:
        return read_bytes(f.read())


if __name__ == "__main__":
    import argparse
    import os
    ap = argparse.ArgumentParser(description="Inspect a .egosession (--write-golden: egomdm_train.golden_session).")
    ap.add_argument("path", nargs="?", help="session file to inspect")
    ap.add_argument("--write-golden", action="store_true", help="write Tests/Golden/session/ (as python3 -m egomdm_train.golden_session)")
    a = ap.parse_args()
    if a.write_golden:  # kept for the C# tests' hint; the writer is egomdm_train.golden_session
        from .golden_session import main as write_golden_main
        write_golden_main([])
    if a.path:
        r = read_session(a.path)
        m = r.session.metadata
        print(f"{a.path}: version 1.{r.minor_version}, {len(r.chunks)} intact chunks, {len(r.session.samples)} samples, "
              f"{r.session.frame_count} body frames, devices {[d.name for d in m.devices]}, height {m.user_height:.3f} m, tags {m.tags}")
        for d in r.damage:
            print("  damage:", d)
