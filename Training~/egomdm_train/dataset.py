"""The training cache: every mocap clip retargeted to our body, with synthetic devices, cond and x.

    python3 -m egomdm_train.dataset build --out Training~/cache/dataset-v2.npz [--variants 3]
        [--amass DIR [--amass-up z|y] [--amass-heldout PATTERN ...]]
    python3 -m egomdm_train.dataset build --out Training~/cache/dataset-release.npz --train-heldout
                                         # the release model's cache: every clip trains but random-val
    python3 -m egomdm_train.dataset build --out Training~/cache/heldout-bodies.npz --only heldout \
        --heldout-heights 1.2 1.5 1.9        # the held-out clips on other bodies (evaluate --by-height)

Arrays are concatenated over frames (all at 60 fps); ``clip_start``/``clip_len`` index them per clip entry
(one entry per clip and body variant). ``cond`` is all-tracked and unmasked: masking is drawn at training
time (``masking.py``). Splits: 0 train, 1 held-out (Bandai styles elderly and youthful, CMU martial: unseen
styles), 2 random-val (about 5 % of the other clips, chosen per clip with a fixed seed: a sanity split from
the training distribution). Only train clips get random body variants (``augment.augment``); held-out clips
can get the same motion on bodies of given heights, proportions kept (``--heldout-heights``), which measures
how the model generalises across body scale on motions it has not seen.

AMASS-style clips (``amass.py``; every ``*.npz`` below ``--amass DIR``, dataset ``amass``, named by their
path below DIR without ``.npz``, style = first folder, action = the file's folder) are train or random-val
by the same rule, held-out when their path below DIR matches a ``--amass-heldout`` glob (``fnmatch``:
``*`` also matches ``/``).
"""
from __future__ import annotations

import argparse
import fnmatch
import glob
import json
import os
import sys
import time
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence

import numpy as np

from . import amass, augment, body, devices, retarget, sample, signals
from .bvh import load_bvh
from .skeleton_map import SkeletonMap, load_skeleton_map

FORMAT_VERSION = 1
SPLIT_TRAIN, SPLIT_HELDOUT, SPLIT_RANDOM_VAL = 0, 1, 2
RANDOM_VAL_FRACTION = 0.05
HELDOUT_STYLES = {"bandai": ("elderly", "youthful"), "cmu": ("martial",)}
DEFAULT_DATA_ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..", "data", "mocap"))
DATASET_ROOTS = {"bandai": "bandai", "cmu": "cmu"}
AMASS = "amass"  # dataset and skeleton map name of AMASS-style clips (no reference BVH)
# A joint moving faster than this between two 60 Hz frames is a capture glitch (a marker swap), not motion:
# 20 m/s is above a kick's foot speed. Clips are cut around such frames.
GLITCH_SPEED = 20.0
GLITCH_MARGIN = 5       # frames dropped either side of a glitch
MIN_SEGMENT = 60        # shorter pieces are dropped


@dataclass
class ClipSource:
    dataset: str   # skeleton map name
    path: str
    name: str      # e.g. dataset-2_walk_normal_001 or salsa/01
    style: str     # Bandai style, CMU folder or AMASS sub-dataset folder
    action: str
    heldout: bool = False  # held-out whatever the style (AMASS clips matching --amass-heldout)


def discover(data_root: str = DEFAULT_DATA_ROOT) -> List[ClipSource]:
    out = []
    for path in sorted(glob.glob(os.path.join(data_root, "bandai", "data", "*.bvh"))):
        stem = os.path.splitext(os.path.basename(path))[0]
        parts = stem.split("_")  # dataset-2_<action>_<style>_<nnn>
        action, style = (parts[1], parts[2]) if len(parts) >= 4 else ("unknown", "unknown")
        out.append(ClipSource("bandai", path, stem, style, action))
    for folder in ("salsa", "martial", "indian"):
        for path in sorted(glob.glob(os.path.join(data_root, "cmu", "train_data_bvh", folder, "*.bvh"))):
            stem = os.path.splitext(os.path.basename(path))[0]
            out.append(ClipSource("cmu", path, f"{folder}/{stem}", folder, folder))
    return out


def discover_amass(amass_root: str, heldout_patterns: Sequence[str] = ()) -> List[ClipSource]:
    """Every ``*.npz`` below ``amass_root``, sorted by its path below it."""
    out = []
    for path in sorted(glob.glob(os.path.join(amass_root, "**", "*.npz"), recursive=True)):
        rel = os.path.relpath(path, amass_root).replace(os.sep, "/")
        parts = rel[:-len(".npz")].split("/")
        style = parts[0] if len(parts) > 1 else "unknown"
        action = parts[-2] if len(parts) > 1 else "unknown"
        held = any(fnmatch.fnmatchcase(rel, pat) for pat in heldout_patterns)
        out.append(ClipSource(AMASS, path, "/".join(parts), style, action, held))
    return out


def is_heldout_clip(c: ClipSource) -> bool:
    """Held out by the validation recipe: an unseen style, or an AMASS path matching --amass-heldout."""
    return c.heldout or c.style in HELDOUT_STYLES.get(c.dataset, ())


def assign_splits(clips: Sequence[ClipSource], seed: int = 0, train_heldout: bool = False) -> np.ndarray:
    """``train_heldout`` (the release cache) puts the held-out clips into the train split. They take no part
    in the random-val draw, so the random-val split holds the same clips as without the flag and the two
    models' random-val figures are measured on the same motion."""
    held = np.array([is_heldout_clip(c) for c in clips], dtype=bool)
    splits = np.where(held, SPLIT_TRAIN if train_heldout else SPLIT_HELDOUT, SPLIT_TRAIN).astype(np.int8)
    # A per-clip draw keyed on the name keeps the split of a clip stable when the clip list changes.
    for i, c in enumerate(clips):
        if not held[i]:
            r = np.random.default_rng([seed, _name_key(c.dataset + "/" + c.name)]).random()
            if r < RANDOM_VAL_FRACTION:
                splits[i] = SPLIT_RANDOM_VAL
    return splits


def _name_key(name: str) -> int:
    h = 1469598103934665603  # FNV-1a 64: stable across runs, unlike Python's salted hash()
    for b in name.encode("utf-8"):
        h = ((h ^ b) * 1099511628211) & ((1 << 64) - 1)
    return h


def clean_segments(motion: retarget.Motion) -> List[retarget.Motion]:
    """The motion cut into glitch-free pieces (usually one: the whole motion)."""
    pos = motion.joints()
    speed = np.linalg.norm(np.diff(pos, axis=0), axis=-1).max(axis=1) * motion.fps
    bad = np.zeros(motion.num_frames, dtype=bool)
    for k in np.nonzero(~(speed < GLITCH_SPEED))[0]:
        bad[max(k - GLITCH_MARGIN, 0):k + 2 + GLITCH_MARGIN] = True
    if not bad.any():
        return [motion]
    out = []
    good = np.concatenate([[False], ~bad, [False]])
    edges = np.nonzero(np.diff(good.astype(np.int8)))[0]
    for s, e in zip(edges[0::2], edges[1::2]):
        if e - s >= MIN_SEGMENT:
            q, r = motion.local_rot[s:e], motion.root[s:e]
            out.append(retarget.Motion(motion.offsets, q, retarget.level_floor(motion.offsets, q, r), motion.fps))
    return out


def clip_arrays(motion: retarget.Motion) -> Dict[str, np.ndarray]:
    """Per-frame arrays of one motion on its body."""
    pos, glob_rot = motion.fk()
    dev = devices.synthesize(pos, glob_rot, motion.offsets)
    cond = signals.compute_cond(dev, body.body_features(motion.offsets))
    contacts = sample.contacts_from_positions(pos)
    x = sample.encode(motion.local_rot, motion.root, motion.offsets, dev, contacts)
    return {
        "cond": cond.astype(np.float32),
        "x": x.astype(np.float32),
        "joints": pos.astype(np.float32),
        "local_rot": motion.local_rot.astype(np.float32),
        "root": motion.root.astype(np.float32),
        "devices": dev.astype(np.float32),
    }


_FRAME_KEYS = ("cond", "x", "joints", "local_rot", "root", "devices")


def build(out: str, variants: int = 3, data_root: str = DEFAULT_DATA_ROOT,
          clips: Optional[Sequence[ClipSource]] = None, seed: int = 0, log=print,
          amass_up: str = "z", amass_heldout: Sequence[str] = (), heldout_heights: Sequence[float] = (),
          only_split: Optional[int] = None, train_heldout: bool = False) -> Dict[str, object]:
    """``amass_up`` is the up axis of the AMASS-style clips among ``clips``; ``amass_heldout`` (the
    patterns that chose their held-out split) is only recorded in the metadata. ``heldout_heights`` adds, for
    every held-out clip, its motion on the clip's own body uniformly scaled to each height (variants 1..n);
    ``only_split`` keeps the clips of that split only. ``train_heldout`` (the release model's cache) trains on
    the held-out clips too, with body variants like every train clip; ``clip_heldout_style`` still marks them,
    so figures on them can be reported as no longer held-out."""
    if train_heldout and heldout_heights:
        raise SystemExit("--train-heldout leaves no held-out split for --heldout-heights")
    for h in heldout_heights:
        if not (np.isfinite(h) and body.HEIGHT_MARGIN < h < 3.0):
            raise ValueError(f"held-out body height {h} m is not a human height")
    clips = list(discover(data_root) if clips is None else clips)
    if not clips:
        raise SystemExit(f"no BVH clips under {data_root} and no AMASS clips")
    amass.world_to_unity(amass_up)  # a wrong axis fails here, not once per clip
    splits = assign_splits(clips, seed, train_heldout)
    used = int(np.sum(splits == only_split)) if only_split is not None else len(clips)
    skeletons: Dict[str, SkeletonMap] = {}
    frames: Dict[str, List[np.ndarray]] = {k: [] for k in _FRAME_KEYS}
    meta: Dict[str, list] = {k: [] for k in ("start", "len", "split", "body", "name", "dataset", "style",
                                             "action", "variant", "height", "source_fps", "heldout_style")}
    total = 0
    failed = []
    t0 = time.time()
    for i, c in enumerate(clips):
        if only_split is not None and splits[i] != only_split:
            continue
        if c.dataset not in skeletons:
            skel = load_skeleton_map(c.dataset)
            skeletons[c.dataset] = skel
        skel = skeletons[c.dataset]
        try:
            if c.dataset == AMASS:
                source = amass.load_amass_clip(c.path, up=amass_up, skel=skel)
                fps = source.fps
                base = amass.retarget_amass(source)
            else:
                clip = load_bvh(c.path)
                if skel.skip_frames and clip.num_frames > skel.skip_frames + 1:
                    clip.motion = clip.motion[skel.skip_frames:]
                fps = skel.source_fps(clip, c.path)
                base = retarget.retarget(clip, skel, None, fps)  # the map's reference_pose
        except Exception as e:  # a broken file is skipped and reported, never the whole build
            failed.append(f"{c.name}: {e}")
            continue
        segments = clean_segments(base)
        if not segments:
            failed.append(f"{c.name}: no glitch-free piece of {MIN_SEGMENT} frames")
            continue
        held = splits[i] == SPLIT_HELDOUT
        n_var = variants if splits[i] == SPLIT_TRAIN else len(heldout_heights) if held else 0
        rng = np.random.default_rng([seed, _name_key(c.dataset + "/" + c.name), 1])
        for si, v in ((si, v) for si in range(len(segments)) for v in range(n_var + 1)):
            seg = segments[si]
            if v == 0:
                m = seg
            elif held:
                m = augment.apply_body(seg, augment.scaled_offsets(seg.offsets, heldout_heights[v - 1], {}))
            else:
                m = augment.augment(seg, rng)
            arr = clip_arrays(m)
            for k in _FRAME_KEYS:
                frames[k].append(arr[k])
            n = m.num_frames
            meta["start"].append(total)
            meta["len"].append(n)
            meta["split"].append(int(splits[i]))
            meta["body"].append(m.offsets.astype(np.float32))
            meta["name"].append(c.name if len(segments) == 1 else f"{c.name}#{si}")
            meta["dataset"].append(c.dataset)
            meta["style"].append(c.style)
            meta["action"].append(c.action)
            meta["variant"].append(v)
            meta["height"].append(body.height(m.offsets))
            meta["source_fps"].append(fps)
            meta["heldout_style"].append(is_heldout_clip(c))
            total += n
        if (i + 1) % 100 == 0 or i + 1 == len(clips):
            el = time.time() - t0
            eta = el / (i + 1) * (len(clips) - i - 1)
            log(f"[dataset] {i + 1}/{len(clips)} clips, {total} frames, {el:.0f} s, ETA {eta:.0f} s", flush=True)

    arrays = {k: np.concatenate(v, axis=0) for k, v in frames.items()}
    split_arr = np.array(meta["split"], dtype=np.int8)
    len_arr = np.array(meta["len"], dtype=np.int64)
    stats = {}
    for s, label in ((SPLIT_TRAIN, "train"), (SPLIT_HELDOUT, "heldout"), (SPLIT_RANDOM_VAL, "random-val")):
        sel = split_arr == s
        orig = sel & (np.array(meta["variant"]) == 0)
        stats[label] = {"entries": int(sel.sum()), "frames": int(len_arr[sel].sum()),
                        "minutes": float(len_arr[sel].sum() / 60.0 / 60.0),
                        "original_minutes": float(len_arr[orig].sum() / 60.0 / 60.0)}
    info = {
        "format": "egomdm-dataset", "version": FORMAT_VERSION, "fps": retarget.TARGET_FPS, "variants": variants,
        "seed": seed, "frames": total, "clips": used, "failed": failed, "splits": stats,
        "heldout_heights": [float(h) for h in heldout_heights], "only_split": only_split,
        "train_heldout": bool(train_heldout),
        "split_codes": {"train": 0, "heldout": 1, "random-val": 2},
        "heldout_styles": {k: list(v) for k, v in HELDOUT_STYLES.items()},
        "augmentation": {"height_range": list(augment.HEIGHT_RANGE), "group_range": list(augment.GROUP_RANGE),
                         "posture_probability": augment.POSTURE_PROBABILITY,
                         "spine_bend_degrees": list(augment.SPINE_BEND_RANGE),
                         "stance_probability": augment.STANCE_PROBABILITY,
                         "stance_degrees": list(augment.STANCE_RANGE)},
        "devices": {"eye_offset": devices.EYE_OFFSET.tolist(), "grip_offsets": [g.tolist() for g in devices.GRIP_OFFSETS],
                    "nominal_height": devices.NOMINAL_HEIGHT, "noise": 0.0},
        "sources": {name: {"dataset": s.dataset, "licence": s.licence, "reference": [s.reference_clip, s.reference_frame]}
                    for name, s in skeletons.items()},
        "build_seconds": time.time() - t0,
    }
    if AMASS in skeletons:
        info["amass"] = {"up": amass_up, "heldout_patterns": list(amass_heldout)}
    arrays.update({
        "clip_start": np.array(meta["start"], dtype=np.int64),
        "clip_len": len_arr,
        "clip_split": split_arr,
        "clip_body": np.stack(meta["body"]).astype(np.float32),
        "clip_name": np.array(meta["name"]),
        "clip_dataset": np.array(meta["dataset"]),
        "clip_style": np.array(meta["style"]),
        "clip_action": np.array(meta["action"]),
        "clip_variant": np.array(meta["variant"], dtype=np.int32),
        "clip_height": np.array(meta["height"], dtype=np.float32),
        "clip_source_fps": np.array(meta["source_fps"], dtype=np.float32),
        "clip_heldout_style": np.array(meta["heldout_style"], dtype=bool),
        "meta_json": np.array(json.dumps(info)),
    })
    os.makedirs(os.path.dirname(os.path.abspath(out)) or ".", exist_ok=True)
    from .atomic import atomic_open
    with atomic_open(out, "wb") as f:  # a file object: numpy appends nothing to its name
        np.savez(f, **arrays)
    log(f"[dataset] wrote {out}: {total} frames, {len(meta['len'])} entries from {used} clips, "
        f"{info['build_seconds']:.0f} s", flush=True)
    for label, s in stats.items():
        log(f"[dataset]   {label}: {s['entries']} entries, {s['frames']} frames, {s['minutes']:.1f} min "
            f"({s['original_minutes']:.1f} min original bodies)", flush=True)
    if failed:
        log(f"[dataset] {len(failed)} clips failed: {failed[:5]}", flush=True)
    return info


def load(path: str) -> Dict[str, np.ndarray]:
    """All arrays of a cache (no pickle needed) plus ``meta`` (the parsed metadata)."""
    with np.load(path, allow_pickle=False) as z:
        d = {k: z[k] for k in z.files}
    d["meta"] = json.loads(str(d.pop("meta_json")))
    return d


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="egomdm_train.dataset")
    sub = ap.add_subparsers(dest="cmd", required=True)
    b = sub.add_parser("build", help="retarget all clips and write the cache")
    b.add_argument("--out", default=os.path.join("Training~", "cache", "dataset-v2.npz"))
    b.add_argument("--variants", type=int, default=3, help="scaled bodies per train clip besides the original")
    b.add_argument("--data-root", default=DEFAULT_DATA_ROOT)
    b.add_argument("--seed", type=int, default=0)
    b.add_argument("--limit", type=int, default=0,
                   help="only the first N clips of the BVH data and N of the AMASS data (smoke tests)")
    b.add_argument("--amass", metavar="DIR", help="also every AMASS-style *.npz below DIR (amass.py)")
    b.add_argument("--amass-up", choices=amass.UP_AXES, default="z",
                   help="up axis of the AMASS files' right-handed world (AMASS: z)")
    b.add_argument("--amass-heldout", metavar="PATTERN", action="append", default=[],
                   help="glob on the path below DIR marking held-out clips (repeatable)")
    b.add_argument("--heldout-heights", metavar="M", type=float, nargs="+", default=[],
                   help="also each held-out clip on its body scaled to these heights in metres (proportions kept)")
    b.add_argument("--only", choices=("train", "heldout", "random-val"), default=None,
                   help="keep the clips of one split only (e.g. a small held-out cache for --heldout-heights)")
    b.add_argument("--train-heldout", action="store_true",
                   help="the release cache: the held-out styles join the train split, body variants and all "
                        "(random-val unchanged)")
    args = ap.parse_args(argv)
    clips = discover(args.data_root)
    extra = discover_amass(args.amass, args.amass_heldout) if args.amass else []
    if args.amass and not extra:
        raise SystemExit(f"no *.npz below {args.amass}")
    if args.limit > 0:
        clips, extra = clips[:args.limit], extra[:args.limit]
    only = {"train": SPLIT_TRAIN, "heldout": SPLIT_HELDOUT, "random-val": SPLIT_RANDOM_VAL}.get(args.only)
    build(args.out, variants=args.variants, data_root=args.data_root, clips=clips + extra, seed=args.seed,
          amass_up=args.amass_up, amass_heldout=args.amass_heldout, heldout_heights=args.heldout_heights,
          only_split=only, train_heldout=args.train_heldout)
    return 0


if __name__ == "__main__":
    sys.exit(main())
