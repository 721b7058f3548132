"""Evaluates trained models on a dataset cache split: predicts x0 per clip, decodes it with the clip's body
and the analytical IK, and reports the seed's metrics (metrics.py) as a Markdown table.

    python3 -m egomdm_train.evaluate --model DIR --data Training~/cache/dataset-v2.npz --split heldout \
        --steps 2 5 10 50 100 --masking none|seed [--baseline DIR] [--max-clips N] [--by-style] [--json out.json]

``--masking seed`` masks the controllers' positions with the contract's synthetic generator (one Pcg32 per
clip, seeded ``--seed + clip index``, windows of 120) and also reports the hand error inside masked segments.
Diffusion noise uses the same per-clip seed. A regression model gives one row whatever ``--steps`` says.
The first row, ``ground-truth``, scores the ground truth against itself: the data's own Jitter, Skate and Ground.
``--by-style`` adds MPJPE and LPE per motion style, and the same with each clip's constant error (in the
heading frame) removed: the share of the error a per-user constant correction could at most recover.
``--calls J`` scores the estimate after J of the K denoiser calls: what each DDIM step adds.
``--filter MINCUTOFF,BETA[,DCUTOFF]`` decodes through the runtime's optional output filter (``smoothing.py``).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from . import body as B
from . import canonical as C
from . import metrics as M
from . import rotations as R
from . import sample as S

SPLITS = {"train": 0, "heldout": 1, "random-val": 2}
COLUMNS = ("MPJPE", "UPE", "LPE", "HPE", "RPE", "MPJVE", "Jitter", "Skate", "Ground", "HPE_masked", "Diversity")

PredictFn = Callable[[object, np.ndarray, int, int], np.ndarray]


EVAL_KEYS = ("cond", "joints", "devices", "clip_start", "clip_len", "clip_split", "clip_body", "clip_name",
             "clip_style", "clip_variant", "clip_height")
STYLE_COLUMNS = ("frames", "MPJPE", "LPE", "MPJPE_offset_free", "LPE_offset_free")


def load_eval_arrays(path: str) -> Dict[str, np.ndarray]:
    """Only the arrays evaluation needs (the cache's x and rotations stay on disk: the full cache is GBs)."""
    with np.load(path, allow_pickle=False) as z:
        return {k: z[k] for k in EVAL_KEYS if k in z.files}


def clip_indices(data: Dict[str, np.ndarray], split: str, max_clips: Optional[int] = None) -> List[int]:
    """Clips of ``split``; ``max_clips`` picks that many evenly spaced over the split (the cache is ordered by
    dataset, action and style, so the first N would all be alike)."""
    idx = np.nonzero(np.asarray(data["clip_split"]) == SPLITS[split])[0]
    return [int(i) for i in spread_evenly(idx, max_clips)]


def spread_evenly(idx: np.ndarray, count: Optional[int]) -> np.ndarray:
    """``count`` entries of ``idx`` evenly spaced over it (all of them when count is None or not smaller)."""
    idx = np.asarray(idx)
    if count and count < len(idx):
        idx = idx[np.unique(np.round(np.linspace(0, len(idx) - 1, count)).astype(int))]
    return idx


def clip_mask(n: int, masking: str, seed: int) -> np.ndarray:
    """[n,2] float32 masks (1 = tracked) of one clip."""
    if masking == "none":
        return np.ones((n, 2), dtype=np.float32)
    from .masking import mask_sequence
    from .rng import Pcg32
    left, right = mask_sequence(Pcg32(seed), n)
    return np.stack([left, right], axis=-1).astype(np.float32)


def decode_settings(foot_plant: float = S.FOOT_PLANT_DEFAULT_WEIGHT, leg_softness: float = S.LEG_SOFTNESS,
                    output_filter: Optional[S.OutputFilter] = None) -> S.IkSettings:
    """The runtime's IK settings with the foot plant weight, both legs' soft reach and the output filter
    (``--foot-plant``, ``--leg-softness``, ``--filter``) set; everything else at its default."""
    legs = S.LimbSettings(softness=leg_softness)
    return S.IkSettings(limbs=S.IkSettings().limbs[:2] + (legs, legs), foot_plant_weight=foot_plant,
                        output_filter=output_filter if output_filter is not None else S.OutputFilter())


def _is_regression(model) -> bool:
    return getattr(model, "mode", "diffusion") == "regression"


def evaluate_model(model, data: Dict[str, np.ndarray], clips: Sequence[int], steps: Sequence[int], masking: str,
                   seed: int = 12345, predict: Optional[PredictFn] = None, diversity_samples: int = 0,
                   ik_settings: Optional[S.IkSettings] = None, log=None,
                   noise_refresh: float = 0.0, styles: Optional[dict] = None,
                   calls: Optional[int] = None, group_by: str = "style",
                   joints: Optional[dict] = None) -> Dict[int, Dict[str, float]]:
    """{K: metrics} over ``clips``; K = 0 for a regression model (one call, no steps).

    ``styles``, when a dict, receives {K: {style: {frames, MPJPE, LPE, MPJPE_offset_free, LPE_offset_free}}}
    with an ``all`` entry: the error per motion style, and what is left of it once each clip's constant error
    (heading frame, ``metrics.clip_offset_free_terms``) is removed; ``group_by`` "height" groups by body
    instead (``body_group``). ``joints``, when a dict, receives {K: ``MetricAccumulator.per_joint``}.
    ``calls`` scores the estimate after that many of the K denoiser calls (``ddim_sample``) instead of the last.
    ``noise_refresh`` and ``calls`` configure the default ``predict`` (``predict_sequence``); a ``predict`` passed
    in brings its own."""
    if predict is None:
        from functools import partial
        from .sampling import predict_sequence
        predict = partial(predict_sequence, noise_refresh=noise_refresh, calls=calls)
    from .masking import apply_mask
    steps = [0] if _is_regression(model) else [int(k) for k in steps]
    acc = {k: M.MetricAccumulator() for k in steps}
    style_sums = {k: {} for k in steps} if styles is not None else None
    if group_by not in ("style", "height"):
        raise ValueError(f"group_by must be 'style' or 'height', got {group_by!r}")
    style_names = data.get("clip_style")
    t0 = time.time()
    frames = 0
    for ci, c in enumerate(clips):
        s, n = int(data["clip_start"][c]), int(data["clip_len"][c])
        cond = np.asarray(data["cond"][s:s + n], dtype=np.float32)
        gt = np.asarray(data["joints"][s:s + n], dtype=np.float64)
        dev = np.asarray(data["devices"][s:s + n], dtype=np.float64)
        body = np.asarray(data["clip_body"][c], dtype=np.float64)
        clip_seed = seed + c
        mask = clip_mask(n, masking, clip_seed)
        cond_m = apply_mask(cond, mask)
        if styles is not None:
            if group_by == "height":
                style = body_group(data, c)
            else:
                style = str(style_names[c]) if style_names is not None else "-"
            _, _, heading = C.frame_from_hmd(dev[:, 0, :3], R.normalize(dev[:, 0, 3:]))  # the same for every K
        for k in steps:
            x0 = predict(model, cond_m, k if k > 0 else None, clip_seed)
            pred = S.decode_session(x0, dev, mask, body, ik_settings)["positions"]
            acc[k].add(pred, gt, mask if masking != "none" else None)
            if styles is not None:
                _add_style_terms(style_sums[k], (style, "all"), pred, gt, heading)
            if diversity_samples > 1 and k > 0:
                more = (predict(model, cond_m, k, clip_seed + 7919 * (i + 1)) for i in range(diversity_samples - 1))
                samples = [pred] + [S.decode_session(x, dev, mask, body, ik_settings)["positions"] for x in more]
                acc[k].add_diversity(np.stack(samples))
        frames += n
        if log is not None:
            el = time.time() - t0
            eta = el / (ci + 1) * (len(clips) - ci - 1)
            log(f"[evaluate] clip {ci + 1}/{len(clips)} frames {frames} elapsed {el:.0f}s eta {eta:.0f}s")
    if styles is not None:
        for k, per in style_sums.items():
            styles[k] = {st: {"frames": frames_of, **{name: total / count if count else float("nan")
                                                      for name, (total, count) in terms.items()}}
                         for st, (frames_of, terms) in per.items()}
    if joints is not None:
        joints.update({k: a.per_joint() for k, a in acc.items()})
    return {k: a.result() for k, a in acc.items()}


def body_group(data: Dict[str, np.ndarray], c: int) -> str:
    """"original" for a clip on its own body (variant 0), else the height of the body it was scaled to
    (``dataset build --heldout-heights``), e.g. "1.20 m"."""
    variant, height = data.get("clip_variant"), data.get("clip_height")
    if variant is None or height is None:
        raise ValueError("grouping by body needs the cache's clip_variant and clip_height (dataset build)")
    if int(variant[c]) == 0:
        return "original"
    return f"{float(height[c]):.2f} m"


def _add_style_terms(sums: dict, keys, pred, gt, heading) -> None:
    """Adds one clip's frames and its plain and clip-offset-free MPJPE/LPE terms under each of ``keys``:
    sums[key] = [frames, {name: [cm sum, count]}]; ``heading`` [n,4] is each frame's yaw rotation."""
    ok = np.all(np.isfinite(pred), axis=(1, 2)) & np.all(np.isfinite(gt), axis=(1, 2))
    pred, gt, heading = pred[ok], gt[ok], heading[ok]
    all_j, low = list(M.GROUPS["MPJPE"]), list(M.GROUPS["LPE"])
    terms = {"MPJPE": M.position_error_terms(pred, gt, all_j), "LPE": M.position_error_terms(pred, gt, low),
             "MPJPE_offset_free": M.clip_offset_free_terms(pred, gt, heading, all_j),
             "LPE_offset_free": M.clip_offset_free_terms(pred, gt, heading, low)}
    for key in keys:
        entry = sums.setdefault(key, [0, {name: [0.0, 0] for name in terms}])
        entry[0] += int(ok.sum())
        for name, (total, count) in terms.items():
            entry[1][name][0] += float(total)
            entry[1][name][1] += int(count)


def _fmt(v) -> str:
    return "-" if v is None or not np.isfinite(v) else f"{v:.2f}"


def _steps_label(steps: int) -> str:
    """The K column: "reg" for a regression row (0), "-" for the ground truth's (-1), else K."""
    return {0: "reg", -1: "-"}.get(steps, str(steps))


def markdown_table(rows: Sequence[dict], masking: str) -> str:
    cols = [c for c in COLUMNS if c != "HPE_masked" or masking != "none"]
    head = "| Model | K | " + " | ".join(c if c != "HPE_masked" else "HPE (masked)" for c in cols) + " |"
    sep = "|---|---|" + "---|" * len(cols)
    lines = [head, sep]
    for r in rows:
        lines.append(f"| {r['model']} | {_steps_label(r['steps'])} | " + " | ".join(_fmt(r["metrics"].get(c)) for c in cols) + " |")
    return "\n".join(lines)


def run(models: Sequence[tuple], data: Dict[str, np.ndarray], split: str, steps: Sequence[int], masking: str,
        max_clips: Optional[int] = None, seed: int = 12345, predict: Optional[PredictFn] = None,
        diversity_samples: int = 0, log=None, reference: bool = True, noise_refresh: float = 0.0,
        by_style: bool = False, ik_settings: Optional[S.IkSettings] = None, calls: Optional[int] = None,
        by_height: bool = False, per_joint: bool = False) -> dict:
    """models: [(label, model)]. Returns the JSON-able report (rows, table, split, clips, frames; with
    ``by_style`` also style_rows and style_table, with ``by_height`` the same grouped by body, ``body_group``;
    with ``per_joint`` joint_rows and joint_table, each joint's PE and Jitter).
    ``ik_settings`` None: the runtime's defaults."""
    if by_style and by_height:
        raise ValueError("group by style or by height, not both")
    group_by = "height" if by_height else "style"
    clips = clip_indices(data, split, max_clips)
    if not clips:
        raise ValueError(f"split {split!r} has no clips in this cache")
    rows = []
    if reference:
        # The data's own smoothness and floor contact: the 30 fps Bandai clips are interpolated to 60 fps, so the
        # ground truth has non-zero Jitter/Skate/Ground that a prediction cannot be expected to beat.
        ref = M.MetricAccumulator()
        for c in clips:
            s, n = int(data["clip_start"][c]), int(data["clip_len"][c])
            gt = np.asarray(data["joints"][s:s + n], dtype=np.float64)
            ref.add(gt, gt)
        rows.append({"model": "ground-truth", "steps": -1, "metrics": {c: float(v) for c, v in ref.result().items()}})
    style_rows, joint_rows = [], []
    for label, model in models:
        styles = {} if by_style or by_height else None
        joints = {} if per_joint else None
        res = evaluate_model(model, data, clips, steps, masking, seed, predict, diversity_samples, log=log,
                             ik_settings=ik_settings, noise_refresh=noise_refresh, styles=styles, calls=calls,
                             group_by=group_by, joints=joints)
        for k, m in res.items():
            rows.append({"model": label, "steps": k, "metrics": {c: float(v) for c, v in m.items()}})
        for k, per in (joints or {}).items():
            joint_rows.append({"model": label, "steps": k, **{name: [float(v) for v in per[name]] for name in per}})
        for k, per in (styles or {}).items():
            for st in sorted(per, key=lambda name: (name == "all", name)):
                style_rows.append({"model": label, "steps": k, "style": st,
                                   "metrics": {c: float(v) for c, v in per[st].items()}})
    frames = int(sum(int(data["clip_len"][c]) for c in clips))
    ik = ik_settings or S.IkSettings()
    plant = ik.sanitized_foot_plant_weight()
    softness = [ik.limbs[limb].sanitized(S.default_limb_settings(limb)).softness for limb in (B.LEFT_LEG, B.RIGHT_LEG)]
    report = {"split": split, "masking": masking, "clips": len(clips), "frames": frames, "seed": seed,
              "noise_refresh": noise_refresh, "foot_plant_weight": plant, "leg_softness": softness, "calls": calls,
              "output_filter": _filter_label(ik.output_filter),
              "rows": rows, "table": markdown_table(rows, masking)}
    if by_style or by_height:
        report["style_rows"] = style_rows
        report["style_table"] = style_table(style_rows, "body" if by_height else "style")
    if per_joint:
        report["joint_rows"] = joint_rows
        report["joint_table"] = joint_table(joint_rows)
    return report


def _filter_label(f: S.OutputFilter) -> str:
    s = f.sanitized()
    return f"{s.min_cutoff:g},{s.beta:g},{s.derivative_cutoff:g}" if s.enabled else "off"


def joint_table(rows: Sequence[dict]) -> str:
    """One line per joint (Mecanim bone names), PE (cm) and Jitter (10^2 m/s^3) for each model row."""
    heads = [f"{r['model']} K={_steps_label(r['steps'])}" for r in rows]
    lines = ["| joint | " + " | ".join(f"{h} PE | {h} Jitter" for h in heads) + " |",
             "|---|" + "---|---|" * len(rows)]
    for j, name in enumerate(B.HUMANOID_BONES):
        lines.append(f"| {name} | " + " | ".join(f"{_fmt(r['PE'][j])} | {_fmt(r['Jitter'][j])}" for r in rows) + " |")
    return "\n".join(lines)


def style_table(rows: Sequence[dict], group: str = "style") -> str:
    lines = [f"| Model | K | {group} | frames | MPJPE | LPE | MPJPE, clip offset removed | LPE, clip offset removed |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        m = r["metrics"]
        lines.append(f"| {r['model']} | {_steps_label(r['steps'])} | {r['style']} | {int(m['frames'])} | " +
                     " | ".join(_fmt(m[c]) for c in STYLE_COLUMNS[1:]) + " |")
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="egomdm_train.evaluate", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True, help="model run folder or checkpoint (egomdm_train.sampling)")
    ap.add_argument("--baseline", default=None, help="a second (e.g. regression) model to report beside it")
    ap.add_argument("--data", required=True, help="dataset cache .npz")
    ap.add_argument("--split", default="heldout", choices=sorted(SPLITS))
    ap.add_argument("--steps", type=int, nargs="+", default=[5])
    ap.add_argument("--masking", default="none", choices=("none", "seed"))
    ap.add_argument("--max-clips", type=int, default=None)
    ap.add_argument("--seed", type=int, default=12345)
    ap.add_argument("--diversity", type=int, default=0, help="samples per input for Diversity (seed: 16); 0 = off")
    ap.add_argument("--noise-refresh", type=float, default=0.0,
                    help="share of the DDIM noise redrawn per frame: 0 one coherent draw (default), 1 independent")
    ap.add_argument("--by-height", action="store_true",
                    help="also MPJPE/LPE per body: original or scaled height (a cache built with --heldout-heights)")
    ap.add_argument("--per-joint", action="store_true", help="also each joint's PE and Jitter (where they sit)")
    ap.add_argument("--by-style", action="store_true",
                    help="also a table per motion style, with the error left once each clip's constant offset is removed")
    ap.add_argument("--foot-plant", type=float, default=S.FOOT_PLANT_DEFAULT_WEIGHT,
                    help="foot plant weight (IkSettings.footPlantWeight; model.md decoding step 0): 0 = off")
    ap.add_argument("--leg-softness", type=float, default=S.LEG_SOFTNESS,
                    help="both legs' soft reach (LimbSettings.softness; model.md decoding step 4): 0 = the hard cap")
    ap.add_argument("--filter", default="off",
                    help="output filter (IkSettings.outputFilter; model.md decoding step 0b): off (default) or "
                         "MINCUTOFF,BETA[,DCUTOFF] (Hz, Hz per unit/s, Hz)")
    ap.add_argument("--calls", type=int, default=None,
                    help="score the estimate after this many of the K denoiser calls (a diagnostic); default all")
    ap.add_argument("--json", default=None)
    a = ap.parse_args(argv)
    if a.by_style and a.by_height:
        ap.error("--by-style and --by-height group the same table: choose one")
    if a.calls is not None and not 1 <= a.calls <= min(a.steps):
        ap.error(f"--calls must be in 1..{min(a.steps)} (the smallest --steps), got {a.calls}")
    try:
        output_filter = S.OutputFilter.parse(a.filter)
    except ValueError as e:
        ap.error(str(e))
    from .atomic import SameFileError, refuse_input_as_output
    if a.json:
        try:  # checked before the run, not after it
            refuse_input_as_output(a.json, [a.data, a.model, a.baseline], "--json")
        except SameFileError as e:
            ap.error(str(e))

    import torch
    torch.set_num_threads(1)
    from .sampling import load_model

    data = load_eval_arrays(a.data)
    models = [(os.path.basename(os.path.normpath(a.model)), load_model(a.model))]
    if a.baseline:
        models.append((os.path.basename(os.path.normpath(a.baseline)), load_model(a.baseline)))
    for _, m in models:
        if hasattr(m, "eval"):
            m.eval()
    report = run(models, data, a.split, a.steps, a.masking, a.max_clips, a.seed, diversity_samples=a.diversity,
                 log=lambda s: print(s, file=sys.stderr, flush=True), noise_refresh=a.noise_refresh,
                 by_style=a.by_style, ik_settings=decode_settings(a.foot_plant, a.leg_softness, output_filter), calls=a.calls,
                 by_height=a.by_height, per_joint=a.per_joint)
    print(f"split {report['split']}, masking {report['masking']}, {report['clips']} clips, "
          f"{report['frames']} frames ({report['frames'] / 3600.0:.1f} min), foot plant {report['foot_plant_weight']}, "
          f"leg softness {report['leg_softness'][0]}, output filter {report['output_filter']}"
          + (f", scored after denoiser call {a.calls}" if a.calls else "") + "\n")
    print(report["table"])
    if a.by_style or a.by_height:
        print("\n" + report["style_table"])
    if a.per_joint:
        print("\n" + report["joint_table"])
    if a.json:
        from .atomic import atomic_open
        with atomic_open(a.json, "w", inputs=[a.data, a.model, a.baseline], encoding="utf-8") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
