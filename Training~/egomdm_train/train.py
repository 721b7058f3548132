"""Trainer: windows of clips, synthetic controller masking, x0-prediction diffusion (or plain regression).

    python3 -m egomdm_train.train --config Training~/configs/default.json [--minutes 80] [--resume]

Everything a run writes lives in Training~/runs/<name>/: last.pt (resumable), best.pt (best proxy on the
random-val split), config.json, log.jsonl (one line per evaluation).
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import os
import sys
import time
from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import torch

from .atomic import atomic_open
from .config import REPO_ROOT, TrainConfig, load_config, resolve_path, to_dict
from .diffusion import Schedule, ddim_sample
from .body import default_offsets
from .evaluate import spread_evenly
from .geometry import geometry_loss
from .loss import masked_mean_with_velocity
from .model import COND_DIM, MASK, X_DIM, EgoMDM, count_parameters, normalisation_stats, parameter_split
from .masking import apply_mask, mask_sequence, mask_window
from .noising import denoiser_inputs
from .rng import Pcg32
from . import mirror, timewarp
from .sampling import load_checkpoint

SPLIT_TRAIN, SPLIT_HELDOUT, SPLIT_VAL = 0, 1, 2
SPLIT_STYLE_VAL = 3  # training styles set aside by the config's val_styles (trainer only, not in the cache)


# ---- data --------------------------------------------------------------------------------------------
@dataclass
class MotionData:
    cond: np.ndarray        # [N, 69] float32, unmasked
    x: np.ndarray           # [N, 125] float32
    clip_start: np.ndarray  # [M]
    clip_len: np.ndarray    # [M]
    clip_split: np.ndarray  # [M]
    clip_style: Optional[np.ndarray] = None  # [M] str (caches from dataset.py have it)
    clip_body: Optional[np.ndarray] = None   # [M, 22, 3] offsets (the geometry loss; default body if absent)
    devices: Optional[np.ndarray] = None     # [N, 3, 7] device poses, loaded only for the grip jitter

    def bodies(self, clips: np.ndarray) -> np.ndarray:
        """[len(clips), 22, 3] body offsets of the given clips."""
        if self.clip_body is None:
            return np.broadcast_to(default_offsets(), (len(clips), 22, 3)).astype(np.float32)
        return self.clip_body[np.asarray(clips, dtype=np.int64)].astype(np.float32)

    def clips(self, split: int) -> np.ndarray:
        return np.nonzero(self.clip_split == split)[0]

    def train_rows(self) -> np.ndarray:
        idx = [np.arange(self.clip_start[c], self.clip_start[c] + self.clip_len[c]) for c in self.clips(SPLIT_TRAIN)]
        return np.concatenate(idx) if idx else np.zeros(0, dtype=np.int64)


def load_cache(path: str, devices: bool = False) -> MotionData:
    """The cache's training arrays; ``devices`` also loads the device poses (the grip jitter needs them)."""
    with np.load(path, allow_pickle=False) as z:
        data = MotionData(cond=np.ascontiguousarray(z["cond"], dtype=np.float32),
                          x=np.ascontiguousarray(z["x"], dtype=np.float32),
                          clip_start=z["clip_start"].astype(np.int64), clip_len=z["clip_len"].astype(np.int64),
                          clip_split=z["clip_split"].astype(np.int64),
                          clip_style=z["clip_style"].astype(str) if "clip_style" in z.files else None,
                          clip_body=z["clip_body"].astype(np.float32) if "clip_body" in z.files else None,
                          devices=z["devices"] if devices and "devices" in z.files else None)
    if data.cond.shape[1] != COND_DIM or data.x.shape[1] != X_DIM:
        raise ValueError(f"{path}: cond/x widths {data.cond.shape[1]}/{data.x.shape[1]}, expected {COND_DIM}/{X_DIM}")
    return data


def set_aside_styles(data: MotionData, styles: Sequence[str]) -> int:
    """Moves the train clips of ``styles`` to the style-val split (model selection on an unseen training
    style, so the held-out split stays a test); returns how many clips moved."""
    if not styles:
        return 0
    if data.clip_style is None:
        raise ValueError("val_styles needs a cache with clip_style (rebuild it with egomdm_train.dataset)")
    known = set(np.unique(data.clip_style[data.clip_split == SPLIT_TRAIN]).tolist())
    missing = [st for st in styles if st not in known]
    if missing:
        raise ValueError(f"val_styles {missing} are not train styles of this cache (train styles: {sorted(known)})")
    sel = (data.clip_split == SPLIT_TRAIN) & np.isin(data.clip_style, list(styles))
    data.clip_split = np.where(sel, SPLIT_STYLE_VAL, data.clip_split)
    return int(sel.sum())


def synthetic_data(clips: int = 24, seed: int = 0, min_len: int = 60, max_len: int = 300) -> MotionData:
    """Smooth random motion with the cache's layout; x depends on cond (and its history) so a model can learn it.

    Used by the tests and by ``--synthetic`` smoke runs; it is not body motion.
    """
    rng = np.random.default_rng(seed)
    lens = rng.integers(min_len, max_len + 1, size=clips)
    starts = np.concatenate([[0], np.cumsum(lens)[:-1]])
    n = int(lens.sum())
    mix = rng.normal(size=(44, X_DIM)).astype(np.float32) * 0.3
    conds, xs = [], []
    for c in range(clips):
        L = int(lens[c])
        phase = rng.uniform(0, 2 * np.pi, size=44)
        freq = rng.uniform(0.02, 0.15, size=44)
        t = np.arange(L)[:, None]
        sig = np.sin(freq * t + phase).astype(np.float32)
        cond = np.zeros((L, COND_DIM), dtype=np.float32)
        cond[:, :45] = np.concatenate([sig[:, :33], sig[:, 33:39], sig[:, 39:44], sig[:, 43:44]], axis=1)[:, :45]
        cond[:, 45:47] = 1.0
        cond[:, 47:] = rng.uniform(0.1, 1.8, size=22).astype(np.float32)
        lagged = np.concatenate([sig[:1], sig[:-1]], axis=0)
        x = np.tanh(0.5 * sig @ mix + 0.5 * lagged @ mix).astype(np.float32)
        conds.append(cond)
        xs.append(x)
    split = np.zeros(clips, dtype=np.int64)
    split[-max(2, clips // 6):] = SPLIT_HELDOUT
    split[-max(2, clips // 6) - 2:-max(2, clips // 6)] = SPLIT_VAL
    return MotionData(np.concatenate(conds), np.concatenate(xs), starts.astype(np.int64), lens.astype(np.int64), split)


def epoch_windows(data: MotionData, window: int, seed: int, epoch: int) -> np.ndarray:
    """[W, 2] (clip, start) for one epoch: about one window per `window` frames of each train clip, shuffled."""
    rng = np.random.default_rng([seed, epoch, 0x5EED])
    rows = []
    for c in data.clips(SPLIT_TRAIN):
        L = int(data.clip_len[c])
        count = max(1, int(math.ceil(L / window)))
        starts = rng.integers(0, max(L - window, 0) + 1, size=count)
        rows.extend((int(c), int(s)) for s in starts)
    out = np.asarray(rows, dtype=np.int64).reshape(-1, 2)
    return out[rng.permutation(len(out))]


def gather_batch(data: MotionData, wins: np.ndarray, window: int, burn_in: int, mask_seeds: List[int],
                 speeds: Optional[Sequence[float]] = None, mirrors: Optional[Sequence[bool]] = None):
    """Arrays for a batch of windows: burn-in cond, window cond (masked), x, loss mask, burn-in validity.

    ``speeds`` (one per window, default 1) plays each window faster or slower (timewarp.py); the window
    keeps its start where the clip allows and moves back where a fast window would run past the clip's end.
    ``mirrors`` (one per window, default False) mirrors a window left to right (mirror.py) before masking.
    """
    b = len(wins)
    cond_w = np.zeros((b, window, COND_DIM), dtype=np.float32)
    x_w = np.zeros((b, window, X_DIM), dtype=np.float32)
    valid = np.zeros((b, window), dtype=np.float32)
    cond_b = np.zeros((b, max(burn_in, 1), COND_DIM), dtype=np.float32)
    has_burn = np.zeros(b, dtype=np.float32)
    for i, (c, s) in enumerate(wins):
        base, L = int(data.clip_start[c]), int(data.clip_len[c])
        f = 1.0 if speeds is None else timewarp.fit_speed(float(speeds[i]), L, min(window, L))
        clip_cond, clip_x = data.cond[base:base + L], data.x[base:base + L]
        if f == 1.0:  # plain slices (a window at the clip's end is cut short, as before the augmentation)
            start, n = s, min(window, L - s)
            cond, x = clip_cond[s:s + n], clip_x[s:s + n]
        else:
            n = min(window, int(math.floor((L - 1) / f + 1e-9)) + 1)
            start = min(float(s), L - 1 - f * (n - 1))
            pos = timewarp.positions(start, f, n)
            cond, x = timewarp.warp_cond(clip_cond, pos, f), timewarp.sample_rows(clip_x, pos)
        flip = mirrors is not None and bool(mirrors[i])
        if flip:
            cond, x = mirror.mirror_cond(cond), mirror.mirror_x(x)
        cond_w[i, :n] = apply_mask(cond, window_mask(mask_seeds[i], n))
        x_w[i, :n] = x
        valid[i, :n] = 1.0
        if burn_in > 0 and start >= f * burn_in:
            cond_b[i] = (clip_cond[s - burn_in:s] if f == 1.0 else
                         timewarp.warp_cond(clip_cond, timewarp.positions(start - f * burn_in, f, burn_in), f))
            if flip:
                cond_b[i] = mirror.mirror_cond(cond_b[i])
            has_burn[i] = 1.0
    return cond_w, x_w, valid, cond_b, has_burn


def window_mask(seed: int, n: int) -> np.ndarray:
    """[n, 2] mask (1 tracked) of one window from a fresh Pcg32(seed)."""
    left, right = mask_window(Pcg32(seed), n)
    return np.stack([left, right], axis=1)


def mask_seed_for(cfg: TrainConfig, epoch: int, window_index: int) -> int:
    return (cfg.mask_seed * 1_000_003 + epoch * 10_000_019 + window_index) & 0xFFFFFFFFFFFFFFFF


# ---- loss --------------------------------------------------------------------------------------------
def block_weights(cfg: TrainConfig) -> torch.Tensor:
    lw = cfg.loss
    w = torch.zeros(X_DIM)
    w[0:4] = lw.contact
    w[4:13] = lw.root
    w[13:55] = lw.torso_rot
    w[55:79] = lw.limb_rot
    w[79:103] = lw.positions
    w[103:109] = lw.wrist_in_ctrl
    w[109:125] = lw.twist
    return w


def weighted_loss(pred: torch.Tensor, target: torch.Tensor, valid: torch.Tensor, w: torch.Tensor,
                  w_vel: float, w_jerk: float = 0.0) -> Tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    wsum = w.sum()
    return masked_mean_with_velocity(pred, target, valid, lambda d2: (d2 * w).sum(-1) / wsum, w_vel, w_jerk)


# ---- evaluation --------------------------------------------------------------------------------------
def proxy_mpjpe_cm(pred_x: np.ndarray, gt_x: np.ndarray) -> float:
    """Mean error (cm) of the pelvis and the 8 limb joints placed from x (canonical frame; F's evaluate does
    the real decoded metrics)."""
    def joints(x):
        pelvis = x[:, 4:7]
        rel = x[:, 79:103].reshape(-1, 8, 3)
        return np.concatenate([pelvis[:, None], pelvis[:, None] + rel], axis=1)
    return float(np.linalg.norm(joints(pred_x) - joints(gt_x), axis=-1).mean() * 100.0)


@torch.no_grad()
def evaluate_proxy(model: EgoMDM, data: MotionData, split: int, cfg: TrainConfig, masked: bool,
                   device: torch.device) -> Optional[float]:
    clips = spread_evenly(data.clips(split), cfg.eval_clips)  # the cache is ordered by action and style
    if len(clips) == 0:
        return None
    model.eval()
    lens = [min(int(data.clip_len[c]), cfg.eval_frames) for c in clips]
    tmax = max(lens)
    cond = np.zeros((len(clips), tmax, COND_DIM), dtype=np.float32)
    gt = []
    for i, c in enumerate(clips):
        rows = slice(int(data.clip_start[c]), int(data.clip_start[c]) + lens[i])
        cnd = data.cond[rows]
        if masked:  # fixed masks per clip, so evaluations along a run are comparable
            left, right = mask_sequence(Pcg32(1000 + int(c)), lens[i])
            cnd = apply_mask(cnd, np.stack([left, right], axis=1))
        cond[i, :lens[i]] = cnd
        gt.append(data.x[rows])
    ctx, _ = model.encode_sequence(torch.from_numpy(cond).to(device))
    if model.mode == "regression":
        xn = model.regress(ctx)
    else:
        gen = torch.Generator().manual_seed(7)
        noise = torch.randn(ctx.shape[:-1] + (X_DIM,), generator=gen).to(device)
        xn = ddim_sample(lambda xx, tt: model.denoise(xx, tt, ctx), noise, cfg.eval_steps)
    pred = model.denormalise_x(xn).cpu().numpy()
    pred = np.concatenate([pred[i, :lens[i]] for i in range(len(clips))])
    return proxy_mpjpe_cm(pred, np.concatenate(gt))


# ---- progress ----------------------------------------------------------------------------------------
def _fmt_s(s: float) -> str:
    s = max(0, int(s))
    return f"{s // 3600}:{(s // 60) % 60:02d}:{s % 60:02d}"


class Progress:
    """One self-overwriting stderr line (no dependency); a newline when stderr is not a terminal."""

    def __init__(self, every_s: float = 1.0):
        self.every_s = every_s
        self.last = 0.0
        self.tty = sys.stderr.isatty()
        if not self.tty:
            self.every_s = max(every_s, 30.0)

    def update(self, frac: float, text: str, force: bool = False) -> None:
        now = time.time()
        if not force and now - self.last < self.every_s:
            return
        self.last = now
        width = 24
        fill = int(round(min(max(frac, 0.0), 1.0) * width))
        line = f"[{'#' * fill}{'.' * (width - fill)}] {frac * 100:5.1f}% {text}"
        sys.stderr.write(("\r" + line + "\x1b[K") if self.tty else (line + "\n"))
        sys.stderr.flush()

    def close(self) -> None:
        if self.tty:
            sys.stderr.write("\n")
            sys.stderr.flush()


# ---- the loop ----------------------------------------------------------------------------------------
def build_model(cfg: TrainConfig, data: MotionData) -> EgoMDM:
    rows = data.train_rows()
    if rows.size > 2_000_000:  # the statistics converge long before; keep memory and time bounded
        rows = np.sort(np.random.default_rng(cfg.seed).choice(rows, 2_000_000, replace=False))
    cm, cs, xm, xs = normalisation_stats(data.cond[rows], data.x[rows])
    return EgoMDM(cfg.model, cm, cs, xm, xs)


@torch.no_grad()
def ema_update(ema: torch.nn.Module, model: torch.nn.Module, decay: float) -> None:
    """``ema <- decay * ema + (1 - decay) * model`` for every parameter (buffers are copied)."""
    for pe, p in zip(ema.parameters(), model.parameters()):
        pe.mul_(decay).add_(p.detach(), alpha=1.0 - decay)
    for be, b in zip(ema.buffers(), model.buffers()):
        be.copy_(b)


def ema_decay(cfg: TrainConfig, step: int) -> float:
    """The configured decay, lowered over the first steps ((1 + s) / (10 + s)) so the average does not
    hold on to the random initial weights."""
    return min(cfg.ema, (1.0 + step) / (10.0 + step))


def lr_at(cfg: TrainConfig, step: int, progress: float) -> float:
    if step < cfg.warmup_steps:
        return cfg.lr * (step + 1) / cfg.warmup_steps
    p = min(max(progress, 0.0), 1.0)
    return cfg.lr_min + 0.5 * (cfg.lr - cfg.lr_min) * (1.0 + math.cos(math.pi * p))


def save_checkpoint(path: str, state: Dict) -> None:
    from .atomic import atomic_path
    with atomic_path(path, fsync=True) as tmp:  # hours of training: the old checkpoint stays until this one is whole
        torch.save(state, tmp)


class TrainingRun:
    """A run in progress: the model, its average and optimiser, where it stands (step, epoch, window cursor) and
    the running figures; ``checkpoint()`` is what ``last.pt`` and ``best.pt`` hold, so ``--resume`` continues it."""

    def __init__(self, cfg: TrainConfig, data: MotionData, run_dir: str, device: torch.device,
                 minutes: Optional[float], max_steps: Optional[int]):
        self.cfg, self.data, self.run_dir, self.device, self.max_steps = cfg, data, run_dir, device, max_steps
        self.last_path, self.best_path = os.path.join(run_dir, "last.pt"), os.path.join(run_dir, "best.pt")
        self.log_path = os.path.join(run_dir, "log.jsonl")
        self.model = build_model(cfg, data)
        self.opt = torch.optim.AdamW(self.model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
        self.ema: Optional[torch.nn.Module] = None
        self.step, self.epoch, self.cursor, self.elapsed_before, self.best = 0, 0, 0, 0.0, float("inf")
        self.minutes = minutes
        self.frames_done, self.loss_ema, self.vel_ema = 0, None, None
        self.history: List[Dict] = []
        self.start = time.time()

    @property
    def budget_s(self) -> Optional[float]:
        return None if self.minutes is None else self.elapsed_before + self.minutes * 60.0

    def elapsed(self) -> float:
        return self.elapsed_before + time.time() - self.start

    def lr_progress(self) -> float:
        # The cosine follows the planned length (steps or time budget); --max-steps only stops early, so a
        # run cut into pieces with --resume follows the same schedule as one uninterrupted run.
        parts = [self.step / self.cfg.total_steps]
        if self.budget_s:
            parts.append(self.elapsed() / self.budget_s)
        return max(parts)

    def fraction_done(self) -> float:
        return max(self.lr_progress(), self.step / self.max_steps if self.max_steps else 0.0)

    def finished(self) -> bool:
        return ((self.max_steps is not None and self.step >= self.max_steps)
                or (self.budget_s is not None and self.elapsed() >= self.budget_s)
                or self.step >= self.cfg.total_steps)

    def checkpoint(self) -> Dict:
        return {"config": to_dict(self.cfg), "model": {k: v.detach().cpu() for k, v in self.model.state_dict().items()},
                "ema": None if self.ema is None else {k: v.detach().cpu() for k, v in self.ema.state_dict().items()},
                "optimizer": self.opt.state_dict(), "step": self.step, "epoch": self.epoch, "cursor": self.cursor,
                "elapsed_s": self.elapsed(), "best": self.best, "torch_rng": torch.get_rng_state(),
                "format": "egomdm-train-checkpoint", "version": 1}


def apply_grip_jitter(cfg: TrainConfig, data: MotionData) -> int:
    """``devices.grip_jitter`` on the training clips (grip_jitter.py), in place, before the normalisation
    statistics; held-out and validation clips keep the nominal grip. Off: nothing is touched (returns 0)."""
    g = cfg.devices.grip_jitter
    g.validate()
    if not g.enabled:
        return 0
    if data.devices is None:
        raise ValueError("devices.grip_jitter needs the cache's device poses (load_cache(..., devices=True)); "
                         "synthetic data has none")
    from . import grip_jitter
    return grip_jitter.apply(data.cond, data.x, data.devices, data.clip_start, data.clip_len,
                             data.clips(SPLIT_TRAIN), g, cfg.seed)


def start_run(cfg: TrainConfig, data: MotionData, run_dir: str, minutes: Optional[float], resume: bool,
              device: str, max_steps: Optional[int], quiet: bool) -> TrainingRun:
    """Seeds, builds the model and optimiser (or restores them from ``last.pt``), writes config.json."""
    torch.manual_seed(cfg.seed)
    dev = torch.device(device)
    moved = set_aside_styles(data, cfg.val_styles)
    if moved and not quiet:
        print(f"style-val: {moved} clips of {', '.join(cfg.val_styles)} set aside from training", flush=True)
    jittered = apply_grip_jitter(cfg, data)
    if jittered and not quiet:
        g = cfg.devices.grip_jitter
        print(f"grip jitter: {jittered} training clips, +-{g.position_cm} cm, up to {g.rotation_deg} degrees", flush=True)
    os.makedirs(run_dir, exist_ok=True)
    run = TrainingRun(cfg, data, run_dir, dev, minutes, max_steps)
    ck = load_checkpoint(run.last_path) if resume and os.path.isfile(run.last_path) else None
    if ck is not None:
        run.model.load_state_dict(ck["model"])
        run.opt.load_state_dict(ck["optimizer"])
        run.step, run.epoch, run.cursor = ck["step"], ck["epoch"], ck["cursor"]
        run.elapsed_before, run.best = ck["elapsed_s"], ck.get("best", float("inf"))
        torch.set_rng_state(ck["torch_rng"])
        if not quiet:
            print(f"resumed {run.last_path}: step {run.step}, epoch {run.epoch}, {run.elapsed_before / 60:.1f} min done",
                  flush=True)
    run.model.to(dev)
    if cfg.ema > 0:
        run.ema = copy.deepcopy(run.model)
        if ck is not None and ck.get("ema") is not None:
            run.ema.load_state_dict(ck["ema"])
        run.ema.to(dev)
    for s in run.opt.state.values():
        for k, v in s.items():
            if torch.is_tensor(v):
                s[k] = v.to(dev)
    with atomic_open(os.path.join(run_dir, "config.json"), "w", encoding="utf-8") as f:
        json.dump(to_dict(cfg), f, indent=2)
    enc_p, den_p = parameter_split(run.model)
    if not quiet:
        print(f"model {cfg.model.mode}: {count_parameters(run.model):,} parameters (encoder {enc_p:,}, denoiser {den_p:,}); "
              f"train clips {len(data.clips(SPLIT_TRAIN))}, frames {data.train_rows().size:,}; device {dev}", flush=True)
    return run


def next_windows(run: TrainingRun, wins: np.ndarray):
    """The next batch of training windows (a new shuffle at each epoch's end) and each window's draws: its
    masking seed, playback speed and whether it is mirrored. Returns (windows of the epoch, batch, seeds,
    speeds or None, mirrors or None)."""
    cfg = run.cfg
    if run.cursor >= len(wins):
        run.epoch, run.cursor = run.epoch + 1, 0
        wins = epoch_windows(run.data, cfg.window, cfg.seed, run.epoch)
    batch = wins[run.cursor: run.cursor + cfg.batch]
    seeds = [mask_seed_for(cfg, run.epoch, run.cursor + i) for i in range(len(batch))]
    run.cursor += len(batch)
    speeds = None
    if (cfg.speed_min, cfg.speed_max) != (1.0, 1.0):
        speeds = [timewarp.draw_speed(np.random.default_rng([sd, 0x5BEED]), cfg.speed_min, cfg.speed_max)
                  for sd in seeds]
    mirrors = None
    if cfg.mirror > 0:
        mirrors = [np.random.default_rng([sd, 0x312303]).random() < cfg.mirror for sd in seeds]
    return wins, batch, seeds, speeds, mirrors


def batch_loss(run: TrainingRun, schedule: Schedule, weights: torch.Tensor, batch: np.ndarray, seeds: List[int],
               speeds, mirrors):
    """Forward pass of one batch: the encoder (its state warmed up on the burn-in frames), the denoiser (or the
    regression head) and the losses. Returns (loss, velocity term, valid-frame mask)."""
    cfg, model, dev = run.cfg, run.model, run.device
    cond_w, x_w, valid, cond_b, has_burn = gather_batch(run.data, batch, cfg.window, cfg.burn_in, seeds, speeds,
                                                        mirrors)
    cond_w, x_w = torch.from_numpy(cond_w).to(dev), torch.from_numpy(x_w).to(dev)
    valid, has_burn = torch.from_numpy(valid).to(dev), torch.from_numpy(has_burn).to(dev)
    h0 = None
    if cfg.burn_in > 0 and bool(has_burn.any()):
        with torch.no_grad():
            _, hb = model.encode_sequence(torch.from_numpy(cond_b).to(dev))
            h0 = hb * has_burn[:, None]
    noise = None
    if cfg.cond_noise > 0:
        noise = torch.randn_like(cond_w) * cfg.cond_noise
        noise[..., MASK.start:] = 0.0   # mask flags and body are exact
    ctx, _ = model.encode_sequence(cond_w, h0, noise)
    x0n = model.normalise_x(x_w)
    if cfg.model.mode == "regression":
        pred = model.regress(ctx)
    else:
        x_t, t = denoiser_inputs(model, schedule, x0n, ctx, cfg)
        pred = model.denoise(x_t, t.to(torch.float32).unsqueeze(-1), ctx)
    loss, _, vel = weighted_loss(pred, x0n, valid, weights, cfg.loss.velocity, cfg.loss.jerk)
    if cfg.loss.geometry > 0:
        body = run.data.bodies(batch[:, 0])
        if mirrors is not None:
            body = np.where(np.asarray(mirrors)[:, None, None], mirror.mirror_offsets(body), body)
        body = torch.from_numpy(np.ascontiguousarray(body, dtype=np.float32)).to(dev)
        geo, _, _ = geometry_loss(model.denormalise_x(pred), x_w, body, valid, cfg.loss.velocity,
                                  cfg.loss.geometry_legs, cfg.loss.jerk)
        loss = loss + cfg.loss.geometry * geo
    return loss, vel, valid


def optimiser_step(run: TrainingRun, loss: torch.Tensor) -> float:
    """One AdamW step at the schedule's learning rate (returned), then the weight average follows."""
    cfg = run.cfg
    lr = lr_at(cfg, run.step, run.lr_progress())
    for g in run.opt.param_groups:
        g["lr"] = lr
    run.opt.zero_grad(set_to_none=True)
    loss.backward()
    if cfg.grad_clip > 0:
        torch.nn.utils.clip_grad_norm_(run.model.parameters(), cfg.grad_clip)
    run.opt.step()
    if run.ema is not None:
        ema_update(run.ema, run.model, ema_decay(cfg, run.step))
    return lr


def count_step(run: TrainingRun, loss: torch.Tensor, vel: torch.Tensor, valid: torch.Tensor) -> None:
    """Advances the step and the running loss figures; a non-finite loss stops the run."""
    run.step += 1
    run.frames_done += int(valid.sum().item())
    lv = float(loss.item())
    if not math.isfinite(lv):
        raise FloatingPointError(f"loss became {lv} at step {run.step}; lower lr or check the data")
    run.loss_ema = lv if run.loss_ema is None else 0.98 * run.loss_ema + 0.02 * lv
    run.vel_ema = float(vel.item()) if run.vel_ema is None else 0.98 * run.vel_ema + 0.02 * float(vel.item())


def evaluate_and_log(run: TrainingRun, progress: Progress, quiet: bool) -> Dict:
    """The proxy errors of the averaged model (what best.pt and the export hold) on the validation splits;
    saves best.pt when the selection split improved, appends the record to log.jsonl."""
    cfg, data, dev = run.cfg, run.data, run.device
    t0 = time.time()
    judged = run.model if run.ema is None else run.ema
    rec = {"step": run.step, "epoch": run.epoch, "elapsed_min": round(run.elapsed() / 60, 2),
           "loss": run.loss_ema, "loss_vel": run.vel_ema,
           "val_cm": evaluate_proxy(judged, data, SPLIT_VAL, cfg, False, dev),
           "heldout_cm": evaluate_proxy(judged, data, SPLIT_HELDOUT, cfg, False, dev),
           "heldout_masked_cm": evaluate_proxy(judged, data, SPLIT_HELDOUT, cfg, True, dev)}
    if cfg.val_styles:
        rec["style_val_cm"] = evaluate_proxy(judged, data, SPLIT_STYLE_VAL, cfg, False, dev)
    run.model.train()
    # best.pt: an unseen training style when the config sets one aside, else the random-val split
    score = next((rec[k] for k in ("style_val_cm", "val_cm", "heldout_cm") if rec.get(k) is not None), None)
    if score is not None and score < run.best:
        run.best = score
        save_checkpoint(run.best_path, run.checkpoint())
        rec["best"] = True
    rec["eval_s"] = round(time.time() - t0, 1)
    with open(run.log_path, "a", encoding="utf-8") as f:  # append-only: a cut run loses at most this line
        f.write(json.dumps(rec) + "\n")
    run.history.append(rec)
    if not quiet:
        progress.close()
        print("eval " + " ".join(f"{k}={v:.3f}" if isinstance(v, float) else f"{k}={v}" for k, v in rec.items()),
              flush=True)
    return rec


def finish_run(run: TrainingRun, progress: Progress, quiet: bool) -> Dict:
    """The final evaluation and checkpoints (best.pt is the last state when no evaluation ran); the summary."""
    if not quiet:
        progress.close()
    final = evaluate_and_log(run, progress, quiet) if run.step > 0 else None
    save_checkpoint(run.last_path, run.checkpoint())
    if not os.path.isfile(run.best_path):
        save_checkpoint(run.best_path, run.checkpoint())
    summary = {"run_dir": run.run_dir, "steps": run.step, "epochs": run.epoch, "elapsed_min": run.elapsed() / 60,
               "frames_per_s": run.frames_done / max(time.time() - run.start, 1e-6), "loss": run.loss_ema,
               "final_eval": final, "best_val_cm": run.best, "history": run.history}
    if not quiet:
        print(f"done: {run.step} steps, {summary['elapsed_min']:.1f} min, {summary['frames_per_s']:,.0f} frames/s; "
              f"best proxy {run.best:.2f} cm; checkpoints in {run.run_dir}", flush=True)
    return summary


def train(cfg: TrainConfig, data: MotionData, run_dir: str, minutes: Optional[float] = None, resume: bool = False,
          device: str = "cpu", max_steps: Optional[int] = None, quiet: bool = False) -> Dict:
    """Trains until the time budget, ``max_steps`` or ``cfg.total_steps``; returns a summary dict."""
    run = start_run(cfg, data, run_dir, minutes, resume, device, max_steps, quiet)
    schedule = Schedule(run.device)
    weights = block_weights(cfg).to(run.device)
    run.start = time.time()
    last_ckpt = last_eval = run.start
    progress = Progress()
    wins = epoch_windows(data, cfg.window, cfg.seed, run.epoch)
    run.model.train()
    while not run.finished():
        wins, batch, seeds, speeds, mirrors = next_windows(run, wins)
        loss, vel, valid = batch_loss(run, schedule, weights, batch, seeds, speeds, mirrors)
        lr = optimiser_step(run, loss)
        count_step(run, loss, vel, valid)
        now = time.time()
        if not quiet:
            fps = run.frames_done / max(now - run.start, 1e-6)
            f = run.fraction_done()
            eta = (now - run.start) * (1 - f) / max(f, 1e-9)
            progress.update(f, f"step {run.step} ep {run.epoch} loss {run.loss_ema:.4f} lr {lr:.2e} {fps:,.0f} frames/s "
                               f"elapsed {_fmt_s(run.elapsed())} ETA {_fmt_s(eta)}")
        if now - last_ckpt >= cfg.checkpoint_minutes * 60:
            save_checkpoint(run.last_path, run.checkpoint())
            last_ckpt = now
        if now - last_eval >= cfg.eval_minutes * 60:
            evaluate_and_log(run, progress, quiet)
            last_eval = time.time()
    return finish_run(run, progress, quiet)


def main(argv: Optional[List[str]] = None) -> None:
    p = argparse.ArgumentParser(description="Train the EgoMDM model (see Training~/README.md)")
    p.add_argument("--config", default=None, help="JSON config (Training~/configs/*.json)")
    p.add_argument("--name", default=None, help="run name (default: the config's name)")
    p.add_argument("--runs", default="Training~/runs", help="folder of runs")
    p.add_argument("--minutes", type=float, default=None, help="time budget; ends cleanly with checkpoints")
    p.add_argument("--max-steps", type=int, default=None)
    p.add_argument("--resume", action="store_true", help="continue from <run>/last.pt")
    p.add_argument("--device", default="cpu", help="cpu or cuda")
    p.add_argument("--threads", type=int, default=1, help="torch CPU threads (the machine is shared: 1)")
    p.add_argument("--synthetic", action="store_true", help="train on synthetic arrays (smoke test, no cache)")
    a = p.parse_args(argv)
    torch.set_num_threads(a.threads)
    cfg = load_config(resolve_path(a.config) if a.config else None)
    if a.name:
        cfg.name = a.name
    if a.synthetic:
        data = synthetic_data(seed=cfg.seed)
    else:
        cache = resolve_path(cfg.cache)
        if not os.path.isfile(cache):
            sys.exit(f"dataset cache {cache} not found: build it with "
                     f"`python3 -m egomdm_train.dataset build --out Training~/cache/dataset-v2.npz` (or use --synthetic)")
        t0 = time.time()
        data = load_cache(cache, devices=cfg.devices.grip_jitter.enabled)
        print(f"loaded {cache}: {data.cond.shape[0]:,} frames, {len(data.clip_len)} clips in {time.time() - t0:.0f} s",
              flush=True)
    run_dir = os.path.join(resolve_path(a.runs), cfg.name)
    train(cfg, data, run_dir, minutes=a.minutes, resume=a.resume, device=a.device, max_steps=a.max_steps)


if __name__ == "__main__":
    main()
