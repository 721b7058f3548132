"""Recorded sessions (.egosession, Documentation~/session-format.md) from mocap: what a headset and two
controllers would have reported, with the true body as ground truth.

    python3 -m egomdm_train.make_sessions --data Training~/cache/dataset-v2.npz --split heldout --out DIR \
        [--max-seconds S] [--max-total-seconds T] [--clips NAME ...] [--device-rate HZ]
    python3 -m egomdm_train.make_sessions --bvh FILE.bvh [FILE.bvh ...] [--skeleton auto|bandai|cmu] --out DIR

The cache path reuses the devices the dataset synthesised (so sessions match what the model was evaluated
on); the BVH path runs the same retargeting and device synthesis (retarget.py, devices.py) on the file alone
(the skeleton map carries its reference pose). A malformed BVH, a skeleton that does not fit or an output that
is an input stops the command with one line and exit status 2 before anything is written.
Every device is tracked throughout: masking is the evaluator's choice, not the recording's.
"""
from __future__ import annotations

import argparse
import os
import re
import sys
from typing import Dict, Iterable, List, Optional, Sequence

import numpy as np

from . import body
from . import rotations as R
from . import session as S

FPS = 60.0
DEVICE_NAMES = ("head", "left", "right")


def device_samples(devices: np.ndarray, rate: float = FPS) -> np.ndarray:
    """Sample records from 60 Hz device poses [F,3,7], interleaved head, left, right per instant as a runtime
    reports them. At another ``rate`` the poses are resampled (lerp / shortest-arc slerp) at k / rate."""
    f = devices.shape[0]
    if f == 0:
        return np.zeros(0, S.SAMPLE_DTYPE)
    if rate == FPS:
        t = np.arange(f) / FPS
        pos, rot = devices[:, :, :3], devices[:, :, 3:7]
    else:
        t = np.arange(int(np.floor((f - 1) / FPS * rate + 1e-9)) + 1) / rate
        x = np.minimum(t * FPS, f - 1)
        i0 = np.minimum(np.floor(x).astype(np.int64), max(f - 2, 0))
        i1 = np.minimum(i0 + 1, f - 1)
        w = (x - i0)[:, None]
        pos = devices[i0, :, :3] * (1 - w[..., None]) + devices[i1, :, :3] * w[..., None]
        rot = R.slerp(devices[i0, :, 3:7], devices[i1, :, 3:7], np.broadcast_to(w, (len(t), 3)))
    n = len(t)
    out = np.zeros(n * 3, S.SAMPLE_DTYPE)
    out["device"] = np.tile(np.arange(3, dtype=np.uint8), n)
    out["flags"] = 1
    out["t"] = np.repeat(t, 3)
    out["pos"] = np.asarray(pos, dtype=np.float32).reshape(n * 3, 3)
    out["rot"] = np.asarray(rot, dtype=np.float32).reshape(n * 3, 4)
    return out


def build_session(devices: np.ndarray, joints: np.ndarray, local_rot: np.ndarray, root: np.ndarray,
                  offsets: np.ndarray, tags: Sequence = (), device_rate: float = FPS,
                  creation_time: float = 0.0) -> S.Session:
    """One session from per-frame 60 Hz arrays of a clip and its body's rest offsets [22,3]."""
    offsets = np.asarray(offsets, dtype=np.float64)
    m = S.SessionMetadata(
        creation_time_unix=creation_time,
        user_height=float(body.height(offsets)),
        body_frame_rate=FPS,
        devices=[S.DeviceInfo(n, float(device_rate)) for n in DEVICE_NAMES],
        rest_offsets=offsets.astype(np.float32),
        model_hash="",
        tags=[(str(k), str(v)) for k, v in tags],
    )
    t = np.arange(len(root)) / FPS
    frames = S.make_frames(t, root, joints, local_rot)
    return S.Session(m, device_samples(np.asarray(devices, dtype=np.float64), device_rate), frames)


def safe_file_name(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("_") or "session"


def _frames_for(length: int, max_seconds: Optional[float]) -> int:
    return length if not max_seconds else min(length, int(round(max_seconds * FPS)))


def sessions_from_cache(cache: Dict[str, np.ndarray], split: Optional[int], names: Sequence[str] = (),
                        max_seconds: Optional[float] = None, max_total_seconds: Optional[float] = None,
                        device_rate: float = FPS, start_seconds: float = 0.0) -> Iterable:
    """Yields (file stem, Session) for the cache's clips of ``split`` (or the named clips), original bodies only."""
    meta = cache.get("meta", {})
    licences = {k: v.get("licence", "") for k, v in meta.get("sources", {}).items()} if isinstance(meta, dict) else {}
    clip_names = [str(n) for n in cache["clip_name"]]
    variants = cache["clip_variant"] if "clip_variant" in cache else np.zeros(len(clip_names), np.int32)
    if names:
        order = []
        for n in names:
            hits = [i for i, c in enumerate(clip_names) if c == n and variants[i] == 0]
            if not hits:
                raise SystemExit(f"clip {n!r} not in the cache")
            order.append(hits[0])
    else:
        order = [i for i in range(len(clip_names)) if variants[i] == 0 and (split is None or cache["clip_split"][i] == split)]
    budget = None if not max_total_seconds else int(round(max_total_seconds * FPS))
    first = int(round(start_seconds * FPS))
    for i in order:
        start, length = int(cache["clip_start"][i]), int(cache["clip_len"][i])
        skip = min(first, max(length - 1, 0))
        n = _frames_for(length - skip, max_seconds)
        if budget is not None:
            n = min(n, budget)
            if n <= 0:
                break
            budget -= n
        sl = slice(start + skip, start + skip + n)
        dataset = str(cache["clip_dataset"][i]) if "clip_dataset" in cache else ""
        tags = [("source", "dataset-cache"), ("clip", clip_names[i]), ("dataset", dataset),
                ("split", str(int(cache["clip_split"][i])))]
        for key in ("clip_style", "clip_action"):
            if key in cache:
                tags.append((key[5:], str(cache[key][i])))
        if skip:
            tags.append(("start_frame", str(skip)))
        if licences.get(dataset):
            tags.append(("licence", licences[dataset]))
        # Root as the cache holds it, joints from the cache: ground truth exactly as the model was scored on.
        yield safe_file_name(clip_names[i]), build_session(
            cache["devices"][sl], cache["joints"][sl], cache["local_rot"][sl], cache["root"][sl],
            cache["clip_body"][i], tags, device_rate)


def detect_skeleton(clip) -> str:
    """The skeleton map a BVH needs, from its joint names (Bandai's "Hips", CMU cgspeed's "hip")."""
    names = set(clip.names())
    if "Hips" in names and "UpperLeg_L" in names:
        return "bandai"
    if "hip" in names and "lThigh" in names:
        return "cmu"
    raise SystemExit("cannot tell the skeleton of this BVH (neither Bandai nor CMU joint names); pass --skeleton")


def sessions_from_bvh(paths: Sequence[str], skeleton: str = "auto", max_seconds: Optional[float] = None,
                      device_rate: float = FPS, warn=None) -> List:
    """(file stem, Session) straight from BVH files through the dataset's retargeting and devices, from the
    files alone: the alignment pose is the skeleton map's ``reference_pose``. Every file is parsed before the
    first is converted, so a malformed one (``BvhFormatError``) stops the run before anything is made;
    ``warn(message)`` gets what the parser accepted with a warning (a motion cut off before its Frames count)."""
    from . import devices, retarget
    from .bvh import load_bvh
    from .skeleton_map import load_skeleton_map
    clips = [load_bvh(path) for path in paths]
    maps, out = {}, []
    for path, clip in zip(paths, clips):
        for w in clip.warnings:
            (warn or (lambda m: print("warning: " + m, file=sys.stderr)))(w)
        name = detect_skeleton(clip) if skeleton == "auto" else skeleton
        if name not in maps:
            maps[name] = load_skeleton_map(name)
        skel = maps[name]
        if skel.skip_frames and clip.num_frames > skel.skip_frames + 1:
            clip.motion = clip.motion[skel.skip_frames:]
        try:
            motion = retarget.retarget(clip, skel, None, skel.source_fps(clip, path))
        except KeyError as e:  # a joint the map names is not in this file
            raise ValueError(f"{path}: not a {name} skeleton: {e.args[0]} (pass the right --skeleton)") from None
        n = _frames_for(motion.num_frames, max_seconds)
        motion = retarget.Motion(motion.offsets, motion.local_rot[:n], motion.root[:n], motion.fps)
        joints, glob_rot = motion.fk()
        dev = devices.synthesize(joints, glob_rot, motion.offsets)
        stem = os.path.splitext(os.path.basename(path))[0]
        tags = [("source", "bvh"), ("clip", stem), ("dataset", name), ("licence", getattr(skel, "licence", ""))]
        out.append((safe_file_name(stem), build_session(dev, joints, motion.local_rot, motion.root, motion.offsets,
                                                        tags, device_rate)))
    return out


_FRAME_ARRAYS = ("devices", "joints", "local_rot", "root")
_SKIPPED_ARRAYS = ("cond", "x")  # model inputs and targets: a session needs neither


def _memmap_npz_member(path: str, key: str) -> Optional[np.ndarray]:
    """A member of an uncompressed .npz (np.savez) memory-mapped in place, or None if it is compressed."""
    import struct
    import zipfile
    with zipfile.ZipFile(path) as zf:
        info = zf.getinfo(key + ".npy")
    if info.compress_type != zipfile.ZIP_STORED:
        return None
    with open(path, "rb") as f:
        f.seek(info.header_offset)
        local = f.read(30)
        name_len, extra_len = struct.unpack("<HH", local[26:30])
        f.seek(info.header_offset + 30 + name_len + extra_len)
        version = np.lib.format.read_magic(f)
        read_header = np.lib.format.read_array_header_1_0 if version == (1, 0) else np.lib.format.read_array_header_2_0
        shape, fortran, dtype = read_header(f)
        offset = f.tell()
    return np.memmap(path, dtype=dtype, mode="r", offset=offset, shape=shape, order="F" if fortran else "C")


def load_cache(path: str) -> Dict[str, np.ndarray]:
    """The cache's per-clip arrays, with the big per-frame arrays memory-mapped: a few clips out of a
    multi-gigabyte cache cost only their own pages, not a full load."""
    import json
    out: Dict[str, np.ndarray] = {}
    with np.load(path, allow_pickle=False) as z:
        for k in z.files:
            if k in _SKIPPED_ARRAYS:
                continue
            mm = _memmap_npz_member(path, k) if k in _FRAME_ARRAYS else None
            out[k] = mm if mm is not None else z[k]
    out["meta"] = json.loads(str(out.pop("meta_json"))) if "meta_json" in out else {}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="egomdm_train.make_sessions", description=__doc__.split("\n\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--data", help="dataset cache (.npz) written by egomdm_train.dataset")
    src.add_argument("--bvh", nargs="+", help="BVH files to retarget")
    ap.add_argument("--skeleton", default="auto", help="skeleton map of the BVH files: bandai, cmu, auto (from joint names)")
    ap.add_argument("--split", default="heldout", choices=("train", "heldout", "random-val", "all"))
    ap.add_argument("--clips", nargs="*", default=(), help="clip names from the cache (overrides --split)")
    ap.add_argument("--out", required=True, help="output folder")
    ap.add_argument("--max-seconds", type=float, default=None, help="per session")
    ap.add_argument("--max-total-seconds", type=float, default=None, help="over all sessions")
    ap.add_argument("--start-seconds", type=float, default=0.0, help="skip the start of each clip")
    ap.add_argument("--limit", type=int, default=0, help="at most this many sessions")
    ap.add_argument("--device-rate", type=float, default=FPS, help="device sample rate, Hz (60 = the cache's frames)")
    ap.add_argument("--samples-per-chunk", type=int, default=S.DEFAULT_SAMPLES_PER_CHUNK)
    a = ap.parse_args(argv)
    if not a.device_rate > 0:
        ap.error("--device-rate must be positive")

    from .atomic import SameFileError
    from .bvh import BvhFormatError
    try:
        return _make(a)
    except (BvhFormatError, SameFileError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except ValueError as e:  # a skeleton map without reference pose, a BVH whose joints the map lacks
        print(f"error: {e}", file=sys.stderr)
        return 2


def _make(a) -> int:
    inputs = [a.data] if a.data else list(a.bvh)
    if a.data:
        cache = load_cache(a.data)
        split = {"train": 0, "heldout": 1, "random-val": 2, "all": None}[a.split]
        made = sessions_from_cache(cache, split, a.clips, a.max_seconds, a.max_total_seconds, a.device_rate, a.start_seconds)
    else:
        made = sessions_from_bvh(a.bvh, a.skeleton, a.max_seconds, a.device_rate)  # all parsed before any is written
    os.makedirs(a.out, exist_ok=True)
    count = 0
    for stem, sess in made:
        path = os.path.join(a.out, stem + S.FILE_EXTENSION)
        S.write_session(path, sess, a.samples_per_chunk, inputs=inputs)
        print(f"{path}: {sess.frame_count / FPS:.2f} s, {len(sess.samples)} samples, {sess.frame_count} frames, "
              f"height {sess.metadata.user_height:.3f} m, {os.path.getsize(path)} bytes")
        count += 1
        if a.limit and count >= a.limit:
            break
    if count == 0:
        print("no sessions written (no clips matched)", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
