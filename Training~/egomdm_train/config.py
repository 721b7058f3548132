"""Training configuration: a JSON file (Training~/configs/*.json) over these defaults.

Unknown keys are refused so that a typo in a long run's config fails at once instead of being ignored.
"""
from __future__ import annotations

import dataclasses
import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List

from .grip_jitter import GripJitterConfig


@dataclass
class ModelConfig:
    mode: str = "diffusion"          # diffusion | regression
    emb_rest: int = 96               # projection of the 33 "rest" signals
    emb_pos: int = 32                # projection of each controller's position component (6)
    emb_body: int = 16               # projection of height + 21 bone lengths
    hidden: int = 256                # GRU state H
    width: int = 256                 # ctx_dim C = denoiser residual width
    blocks: int = 2                  # denoiser residual blocks
    temb: int = 64                   # sinusoidal timestep features
    temb_hidden: int = 128
    input_scaling: str = "sqrt_alphabar"  # x_t input scaled by sqrt(alphaBar(t)); "none" = checkpoints before it
    dropout: float = 0.0             # on the GRU output and inside the denoiser blocks (training only)


@dataclass
class LossConfig:
    # per block of x (Documentation~/model.md), in the normalised space
    contact: float = 0.5
    root: float = 2.0                # pelvis position + pelvis rot6d
    torso_rot: float = 1.0
    limb_rot: float = 1.0            # wrists, ankles
    positions: float = 2.0           # joints relative to the pelvis
    wrist_in_ctrl: float = 1.0
    twist: float = 0.5
    velocity: float = 8.0            # frame-to-frame differences of the prediction vs ground truth
    geometry: float = 0.0            # decoded torso and IK-target points in metres (geometry.py); 0 = off
    geometry_legs: float = 1.0       # weight of the knees' and ankles' targets among those points (1 = as the rest)
    jerk: float = 0.0                # third differences of the prediction vs ground truth (loss.py); 0 = off


@dataclass
class DevicesConfig:
    # Each training clip's controllers at a grip displaced and turned per clip and hand (grip_jitter.py); off by
    # default, which leaves the cache's arrays untouched.
    grip_jitter: GripJitterConfig = field(default_factory=GripJitterConfig)


@dataclass
class TrainConfig:
    name: str = "default"
    seed: int = 1
    cache: str = "Training~/cache/dataset-v2.npz"
    window: int = 120
    burn_in: int = 60                # frames run without gradient before a window (state not from zeros)
    batch: int = 32
    lr: float = 1e-3
    lr_min: float = 2e-5
    weight_decay: float = 1e-4
    warmup_steps: int = 100
    total_steps: int = 200000        # cosine length when no time budget is given
    grad_clip: float = 1.0
    shared_t: float = 1.0            # share of windows whose frames all get one diffusion step (as at runtime)
    cond_noise: float = 0.01         # device-signal noise, in units of each signal's std (training only)
    own_estimate: float = 0.0        # share of windows noised from the model's own first DDIM estimate, as the
                                     #   sampler's later steps see it, instead of from the data (noising.py); 0 = off
    sampler_t: float = 0.0           # share of windows trained at one of the diffusion steps the runtime sampler
    sampler_steps: int = 5           #   visits (ddim_taus(sampler_steps): 199, 399, ..., 999), the rest at any
                                     #   of the T steps (noising.py); 0 = off
    mask_seed: int = 12345           # masking generator seed = f(mask_seed, epoch, window)
    speed_min: float = 1.0           # playback-speed augmentation (timewarp.py): each window's speed is
    speed_max: float = 1.0           #   log-uniform in [speed_min, speed_max]; 1, 1 = off
    ema: float = 0.0                 # decay of a moving average of the weights, which checkpoints export; 0 = off
    mirror: float = 0.0              # share of training windows mirrored left to right (mirror.py)
    val_styles: List[str] = field(default_factory=list)  # train styles set aside for model selection
    checkpoint_minutes: float = 5.0
    eval_minutes: float = 5.0
    eval_clips: int = 32
    eval_frames: int = 480
    eval_steps: int = 5
    model: ModelConfig = field(default_factory=ModelConfig)
    loss: LossConfig = field(default_factory=LossConfig)
    devices: DevicesConfig = field(default_factory=DevicesConfig)


def _merge(obj: Any, values: Dict[str, Any], where: str) -> Any:
    known = {f.name: f for f in dataclasses.fields(obj)}
    for key, value in values.items():
        if key.startswith("_"):
            continue  # "_comment" keys document a config file
        if key not in known:
            raise KeyError(f"{where}: unknown config key '{key}' (known: {', '.join(sorted(known))})")
        current = getattr(obj, key)
        if dataclasses.is_dataclass(current):
            _merge(current, value, f"{where}.{key}")
        else:
            setattr(obj, key, type(current)(value) if current is not None else value)
    return obj


def load_config(path: str | None = None, overrides: Dict[str, Any] | None = None) -> TrainConfig:
    cfg = TrainConfig()
    if path:
        with open(path, encoding="utf-8") as f:
            _merge(cfg, json.load(f), path)
    if overrides:
        _merge(cfg, overrides, "overrides")
    cfg.devices.grip_jitter.validate()
    if cfg.model.mode not in ("diffusion", "regression"):
        raise ValueError(f"model.mode must be 'diffusion' or 'regression', got '{cfg.model.mode}'")
    return cfg


def config_from_dict(values: Dict[str, Any]) -> TrainConfig:
    return _merge(TrainConfig(), values, "checkpoint")


def to_dict(cfg: TrainConfig) -> Dict[str, Any]:
    return dataclasses.asdict(cfg)


REPO_ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def resolve_path(path: str) -> str:
    """A path as typed, or, when that does not fit the working directory, relative to the repository root.

    Lets the documented commands (``--config Training~/configs/default.json``) work from the repository root
    and from Training~ alike.
    """
    if os.path.isabs(path):
        return path
    here = os.path.abspath(path)
    if os.path.exists(here) or os.path.isdir(os.path.dirname(here)):
        return here
    return os.path.join(REPO_ROOT, path)
